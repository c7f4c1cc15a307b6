#include "dlm/synthetic/dataset.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "dlm/synthetic/driver.h"
#include "dlm/synthetic/leader.h"
#include "dlm/synthetic/paraphraser.h"
#include "geometry/pose.h"

namespace s2t::dlm::synthetic {
namespace {

using geometry::kPi;
using geometry::Pose2;
constexpr double kOvershoot = 1.15;      // 3 sigma of the widest subjective spread (5 %)
constexpr double kMargin = 0.3;          // m the nominal path keeps from the area's edge
constexpr double kReach = 0.5;           // m: a hidden target counts as reached
constexpr double kAngledShortest = 0.5;  // m: nobody gives an angle for a shorter move

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return core::SplitMix64(a * 0x9E3779B97F4A7C15ull ^ b).next();
}

// ------------------------------------------------------------ the leader's choice of directive
struct SessionState {
  const LeaderStyle& leader;
  const DatasetConfig& cfg;
  Pose2 pose;    // robot in the area frame
  Pose2 target;  // hidden from the driver
};

// Short moves are the common ones people ask for; a config may spread a share of the draws
// uniformly (DatasetConfig::uniform_distance_share), drawing once more only then.
double roughDistance(core::SplitMix64& r, double lo, double hi, const DatasetConfig& c) {
  const double u = r.uniform();
  if (c.uniform_distance_share > 0 && r.chance(c.uniform_distance_share)) return lo + (hi - lo) * u;
  return lo + (hi - lo) * u * u;
}

Step translationToward(double bearing, double dist, const SessionState& s, core::SplitMix64& r) {
  const LeaderStyle& L = s.leader;
  const double d = chooseDistance(dist, L, r.next());
  const double a = std::abs(bearing);
  if (r.chance(L.implicit)) {  // said as a place
    if (a < kPi / 8) return Step::goal(d, 0.0);
    if (a > 7 * kPi / 8) return Step::goal(d, kPi);
    if (std::abs(a - kPi / 2) < kPi / 8) return Step::goal(d, std::copysign(kPi / 2, bearing));
    if (std::abs(a - kPi / 4) < kPi / 8 && r.chance(0.5)) return Step::goal(d, std::copysign(kPi / 4, bearing));
  }
  if (a < kPi / 8) return Step::forward(d);
  if (a > 7 * kPi / 8) return Step::backward(d);
  if (std::abs(a - kPi / 2) < kPi / 8) return bearing > 0 ? Step::left(d) : Step::right(d);
  return Step::diagonal(d, std::copysign(a < kPi / 2 ? kPi / 4 : 3 * kPi / 4, bearing));
}

// A diagonal at an angle said in degrees ("3 m at 30 degrees to your right": COMMANDS.md's "or the
// angle said"): `bearing` (rad, + left, in the front half) rounded to 5 degrees and kept within
// 10 to 80 degrees of straight ahead; 45 degrees is left to the named diagonals.
Step angledDiagonal(double bearing, double dist, const SessionState& s, core::SplitMix64& r) {
  constexpr double kStep = kPi / 36;
  double steps = std::clamp(std::round(std::abs(bearing) / kStep), 2.0, 16.0);
  if (steps == 9.0) steps += r.chance(0.5) ? 1.0 : -1.0;
  return Step::diagonal(chooseDistance(dist, s.leader, r.next()), std::copysign(steps * kStep, bearing));
}

Step vagueStep(core::SplitMix64& r) {
  static const Action dirs[] = {Action::Forward, Action::Backward, Action::Left, Action::Right};
  const Action a = dirs[r.below(4)];
  switch (r.below(6)) {
    case 0:  // "a bit to the left" is a slight turn, whatever the verb (COMMANDS.md)
      if (a == Action::Left || a == Action::Right) return Step::turn(a == Action::Left ? 1 : -1, Magnitude::Slight);
      return Step::vague(a, Magnitude::Small);
    case 1:
      return Step::vague(a, Magnitude::Couple);
    case 2:
      return Step::vague(a, Magnitude::Few);
    case 3:
      return Step::vague(a, Magnitude::Unstated);
    case 4:
      return Step::turn(r.chance(0.5) ? 1 : -1, Magnitude::Slight);
    default:
      return Step::turn(r.chance(0.5) ? 1 : -1, Magnitude::Unstated);
  }
}

Step randomStep(const SessionState& s, core::SplitMix64& r) {
  const DatasetConfig& c = s.cfg;
  const double u = r.uniform();
  if (u < 0.6) {
    if (r.chance(c.angled_share))
      return angledDiagonal(std::copysign(r.uniform(0.17, 1.4), r.uniform() - 0.5),
                            roughDistance(r, std::max(c.min_distance, kAngledShortest), c.max_distance, c), s, r);
    static const double bearings[] = {0, 0, kPi, kPi / 2, -kPi / 2, kPi / 4, -kPi / 4, 3 * kPi / 4, -3 * kPi / 4};
    return translationToward(bearings[r.below(9)], roughDistance(r, c.min_distance, c.max_distance, c), s, r);
  }
  if (u < 0.84)
    return Step::turn(std::copysign(chooseAngle(r.uniform(0.17, kPi), s.leader, r.next()), r.uniform() - 0.5));
  if (u < 0.92) return Step::turnAround();
  if (u < 0.96) return Step::undirected(chooseDistance(roughDistance(r, c.min_distance, 4.0, c), s.leader, r.next()));
  return Step::stop();
}

// What a person steering to the hidden target says next.
Step seekingStep(const SessionState& s, core::SplitMix64& r) {
  const Pose2 rel = geometry::relative(s.pose, s.target);
  const double dist = std::min(std::hypot(rel.x, rel.y), s.cfg.max_distance);
  const double bearing = std::atan2(rel.y, rel.x);
  const double a = std::abs(bearing);
  if (a < kPi / 10 || std::abs(a - kPi / 2) < kPi / 10 || (a > 9 * kPi / 10 && dist < 3.0))
    return translationToward(bearing, std::max(dist, s.cfg.min_distance), s, r);
  if (std::abs(std::abs(a - kPi / 2) - kPi / 4) < kPi / 12 && r.chance(0.5))  // near a diagonal
    return translationToward(bearing, std::max(dist, s.cfg.min_distance), s, r);
  if (a > kPi / 18 && a < 4 * kPi / 9 && dist >= kAngledShortest && r.chance(s.cfg.angled_share))  // straight for it
    return angledDiagonal(bearing, dist, s, r);
  if (a > 9 * kPi / 10)
    return r.chance(0.5) ? Step::turnAround() : Step::goal(chooseDistance(dist, s.leader, r.next()), kPi);
  return Step::turn(std::copysign(chooseAngle(a, s.leader, r.next()), bearing));
}

// One part of a sequence: a turn (said or not), a turn-around, a small motion or a translation.
Step sequencePart(const SessionState& s, core::SplitMix64& r) {
  static const double bearings[] = {0, 0, 0, kPi, kPi / 2, -kPi / 2, kPi / 4, -kPi / 4};
  const double u = r.uniform(), side = r.chance(0.5) ? 1.0 : -1.0;
  if (u < 0.22) return Step::turn(side * kPi / 2, Magnitude::Unstated);
  if (u < 0.34) return Step::turn(side * chooseAngle(r.uniform(0.17, kPi), s.leader, r.next()));
  if (u < 0.42) return Step::turnAround();
  if (u < 0.48) return vagueStep(r);
  Step t =
      translationToward(bearings[r.below(8)], roughDistance(r, s.cfg.min_distance, s.cfg.max_distance, s.cfg), s, r);
  return t.action == Action::Goal ? Step::forward(t.distance) : t;  // a place is said alone, not as a later part
}

Directive proposal(const SessionState& s, core::SplitMix64& r) {
  const LeaderStyle& L = s.leader;
  auto one = [&]() -> Step {
    if (r.chance(L.vague)) return vagueStep(r);
    return r.chance(0.5) ? seekingStep(s, r) : randomStep(s, r);
  };
  if (r.chance(L.sequence)) {
    // "turn left and go forward two meters", "forward 2 m then left 2 m, then turn around"
    const int parts = r.chance(0.35) ? 3 : 2;
    std::vector<Step> steps;
    for (int i = 0; i < parts; ++i) {
      Step p = i == 0 && r.chance(0.5) ? one() : sequencePart(s, r);
      if (p.action == Action::Stop || (p.action == Action::Goal && i > 0)) p = Step::turnAround();
      steps.push_back(p);
    }
    return Directive(std::move(steps));
  }
  return Directive(one());
}

bool acceptable(const Directive& d, const SessionState& s) {
  for (const Step& st : d.steps)
    if (isTranslation(st.action) &&
        (st.distance < s.cfg.min_distance - 1e-9 || st.distance > s.cfg.max_distance + 1e-9))
      return false;
  const DemoConfig demo = demoConfigFor(d, s.cfg.demo);
  if (worstCaseDuration(d, slowestDriver(), kOvershoot) > demo.horizon * demo.time_step) return false;
  const double lo = kMargin, hi = s.cfg.area - kMargin;
  for (const Pose2& p : poseChain(d)) {
    const Pose2 w = geometry::compose(s.pose, p);
    if (w.x < lo || w.x > hi || w.y < lo || w.y > hi) return false;
  }
  return true;
}

Directive nextDirective(const SessionState& s, core::SplitMix64& r) {
  for (int attempt = 0; attempt < 40; ++attempt) {
    Directive d = proposal(s, r);
    if (acceptable(d, s)) return d;
  }
  return Directive(Step::turn(kPi / 2, Magnitude::Unstated));  // always fits: turns in place
}

Pose2 randomPose(core::SplitMix64& r, double area) {
  return {r.uniform(1.0, area - 1.0), r.uniform(1.0, area - 1.0), r.uniform(-kPi, kPi)};
}

}  // namespace

DatasetConfig DatasetConfig::training(std::uint64_t seed) {
  DatasetConfig c;
  c.seed = seed;
  return c;
}

DatasetConfig DatasetConfig::withLongCoverage(DatasetConfig c) {
  c.max_distance = 12.5;
  c.uniform_distance_share = 0.5;
  c.area = 20.0;
  c.angled_share = 0.25;
  return c;
}

DatasetConfig DatasetConfig::testSet(std::uint64_t seed) {
  DatasetConfig c;
  c.seed = seed;
  c.split = Split::Test;
  c.sessions = 240;
  c.paraphrases = 0;
  return c;
}

DatasetConfig DatasetConfig::blindSet(std::uint64_t seed) {
  DatasetConfig c = testSet(seed);
  c.split = Split::Blind;
  return c;
}

DatasetPlan plan(const DatasetConfig& c) {
  DatasetPlan p;
  p.sessions = c.sessions;
  p.base_pairs = c.sessions * c.pairs_per_session;
  p.total_pairs = p.base_pairs * (1 + c.paraphrases);
  const bool train = c.split == Split::Train;
  p.leader_styles = train ? kTrainingLeaders : kTestLeaders;
  p.driver_styles = train ? kTrainingDrivers : kTestDrivers;
  return p;
}

Dataset generate(const DatasetConfig& cfg, const std::function<void(double)>& progress) {
  if (cfg.sessions < 0 || cfg.pairs_per_session < 0 || cfg.paraphrases < 0)
    throw std::invalid_argument("dlm::synthetic::generate: counts must be >= 0");
  if (!(cfg.min_distance > 0) || cfg.max_distance < cfg.min_distance || cfg.area < 2 * kMargin + cfg.max_distance / 4)
    throw std::invalid_argument("dlm::synthetic::generate: distance bounds or area do not fit together");
  if (cfg.demo.horizon > 255) throw std::invalid_argument("dlm::synthetic::generate: horizon above 255 poses");
  const bool train = cfg.split == Split::Train;
  const auto leaders = train ? trainingLeaders() : cfg.split == Split::Blind ? blindLeaders() : testLeaders();
  const auto drivers = train ? trainingDrivers() : testDrivers();
  ParaphraseConfig pc;
  pc.count = cfg.paraphrases;
  if (train) {  // augmentation must not leak the test words
    pc.forbidden_words = heldOutWords();
    pc.forbidden_words.insert(pc.forbidden_words.end(), blindWords().begin(), blindWords().end());
  }
  const Paraphraser paraphraser(pc);

  Dataset ds;
  ds.split = cfg.split;
  ds.seed = cfg.seed;
  ds.horizon = cfg.demo.horizon;
  ds.time_step = float(cfg.demo.time_step);
  for (const auto& l : leaders) ds.leaders.push_back(l.name);
  for (const auto& d : drivers) ds.drivers.push_back(d.name);

  for (int si = 0; si < cfg.sessions; ++si) {
    core::SplitMix64 r(mix(cfg.seed, std::uint64_t(si) + (train ? 0 : 0x7E57000000ull)));
    Session session;
    // Cycling the styles keeps every leader and driver in use; the pairing varies.
    session.leader = std::uint16_t(std::size_t(si) % leaders.size());
    session.driver = std::uint16_t((std::size_t(si) / leaders.size() + std::size_t(si) * 7) % drivers.size());
    session.start = randomPose(r, cfg.area);
    session.first_trajectory = std::uint32_t(ds.trajectories.size());
    SessionState st{leaders[session.leader], cfg, session.start, randomPose(r, cfg.area)};
    for (int k = 0; k < cfg.pairs_per_session; ++k) {
      if (geometry::distance(st.pose, st.target) < kReach) st.target = randomPose(r, cfg.area);
      Trajectory t;
      t.session = std::uint32_t(ds.sessions.size());
      t.directive = nextDirective(st, r);
      const Demonstration demo =
          demonstrate(t.directive, drivers[session.driver], r.next(), demoConfigFor(t.directive, cfg.demo));
      t.moving_poses = demo.moving_poses;
      t.poses = demo.poses;
      const Pose2 end = demo.poses.back();
      st.pose = geometry::compose(st.pose, end);
      st.pose.theta = geometry::wrapAngle(st.pose.theta);
      const std::uint32_t index = std::uint32_t(ds.trajectories.size());
      const std::string said = speak(t.directive, st.leader, r.next());
      ds.utterances.push_back({index, false, said});
      for (std::string& p : paraphraser.paraphrase(said, r.next()))
        ds.utterances.push_back({index, true, std::move(p)});
      ds.trajectories.push_back(std::move(t));
    }
    session.trajectories = std::uint32_t(ds.trajectories.size()) - session.first_trajectory;
    ds.sessions.push_back(session);
    if (progress) progress(double(si + 1) / cfg.sessions);
  }
  return ds;
}

}  // namespace s2t::dlm::synthetic
