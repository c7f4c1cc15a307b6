#include "guidance/simulated_leader.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "geometry/pose.h"

namespace s2t::guidance {
namespace {

using dlm::synthetic::Directive;
using dlm::synthetic::Step;
using geometry::kPi;

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return core::SplitMix64(a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull)).next();
}

// What the person sees: the target in the robot's frame.
struct Seen {
  double dist, bearing, along, lateral;
};

Seen look(const geometry::Pose2& robot, const Eigen::Vector2d& target, double noise, core::SplitMix64& r) {
  const geometry::Pose2 rel = geometry::relative(robot, {target.x(), target.y(), 0.0});
  double dist = std::hypot(rel.x, rel.y), bearing = std::atan2(rel.y, rel.x);
  if (noise > 0) {  // a person misjudges both a little, without bias
    dist *= std::max(0.0, 1.0 + noise * r.normal());
    bearing = geometry::wrapAngle(bearing + noise * r.normal());
  }
  return {dist, bearing, dist * std::cos(bearing), dist * std::sin(bearing)};
}

// The four places people name: ahead, left, behind, right.
double nearestCardinal(double bearing) {
  return geometry::wrapAngle(std::round(bearing / (kPi / 2)) * (kPi / 2));
}

class Chooser {
 public:
  Chooser(const LeaderOptions& o, core::SplitMix64& r) : o_(o), r_(r) {}

  double distance(double rough) const {
    return dlm::synthetic::chooseDistance(std::min(rough, o_.max_step), o_.style, r_.next());
  }
  // A move towards a target `rough` m away: a far one is approached in stages.
  double approach(double rough) const { return distance(rough > o_.stage_distance ? rough - o_.stage_short : rough); }
  // A turn toward `bearing`, or nothing when the smallest turn a person says
  // would leave the robot no better aimed than it is.
  std::optional<Step> turnToward(double bearing) const {
    if (std::abs(bearing) > 7 * kPi / 8) return Step::turnAround();
    if (std::abs(bearing) < o_.min_turn) return std::nullopt;
    const double a = dlm::synthetic::chooseAngle(std::abs(bearing), o_.style, r_.next());
    if (std::abs(a - std::abs(bearing)) >= std::abs(bearing)) return std::nullopt;
    return Step::turn(std::copysign(a, bearing));
  }

 private:
  const LeaderOptions& o_;
  core::SplitMix64& r_;
};

std::optional<Step> implicitStep(const Seen& s, const Chooser& c) {
  const double place = nearestCardinal(s.bearing);
  if (std::abs(geometry::wrapAngle(s.bearing - place)) < kPi / 8) return Step::goal(c.distance(s.dist), place);
  return c.turnToward(s.bearing);  // not at a place people name: face the person first
}

// A single translation that leaves a miss the person accepts, if there is one.
std::optional<Step> directMove(const Seen& s, const Chooser& c, double tol) {
  if (std::abs(s.lateral) <= tol && s.along > 0) return Step::forward(c.approach(s.along));
  if (std::abs(s.along) <= tol)
    return s.lateral > 0 ? Step::left(c.distance(s.lateral)) : Step::right(c.distance(-s.lateral));
  if (std::abs(s.lateral) <= tol && s.dist < 2.0) return Step::backward(c.distance(-s.along));
  const double diag = std::copysign(kPi / 4, s.bearing);
  if (s.along > 0 && s.dist * std::abs(std::sin(s.bearing - diag)) <= tol)
    return Step::diagonal(c.approach(s.dist), diag);
  return std::nullopt;
}

// Close by, a person nudges along the larger of the two offsets instead of turning.
Step nudge(const Seen& s, const Chooser& c) {
  if (std::abs(s.along) >= std::abs(s.lateral))
    return s.along > 0 ? Step::forward(c.distance(s.along)) : Step::backward(c.distance(-s.along));
  return s.lateral > 0 ? Step::left(c.distance(s.lateral)) : Step::right(c.distance(-s.lateral));
}

Directive explicitDirective(const Seen& s, const Chooser& c, const LeaderOptions& o, core::SplitMix64& r) {
  if (auto m = directMove(s, c, o.lateral_tolerance)) return Directive(*m);
  if (s.dist < 1.0) return Directive(nudge(s, c));
  const std::optional<Step> turn = c.turnToward(s.bearing);
  if (!turn) return Directive(Step::forward(c.approach(std::max(s.along, 0.25))));
  if (o.sequences && turn->action == dlm::synthetic::Action::Turn && r.chance(o.style.sequence))
    return Directive({*turn, Step::forward(c.approach(s.dist))});
  return Directive(*turn);
}

}  // namespace

SimulatedLeader::SimulatedLeader(LeaderOptions options) : options_(std::move(options)) {}

bool SimulatedLeader::satisfied(const geometry::Pose2& robot, const Eigen::Vector2d& target) const {
  return std::hypot(target.x() - robot.x, target.y() - robot.y) <= options_.success_radius;
}

namespace {

Directive directiveFor(const Seen& s, const LeaderOptions& o, core::SplitMix64& r) {
  const Chooser c(o, r);
  if (o.mode == LeaderMode::kImplicit) {
    if (auto step = implicitStep(s, c)) return Directive(*step);
    return Directive(Step::forward(c.distance(std::max(s.along, 0.25))));
  }
  return explicitDirective(s, c, o, r);
}

bool endsClear(const geometry::Pose2& robot, const Directive& d, const LeaderOptions& o) {
  const geometry::Pose2 end = geometry::compose(robot, dlm::synthetic::finalPose(d));
  return std::none_of(o.obstacles.begin(), o.obstacles.end(), [&](const maps::Obstacle& ob) {
    return ob.signedDistanceXY({end.x, end.y}) < o.keep_clear;
  });
}

}  // namespace

std::optional<Directive> SimulatedLeader::decide(const geometry::Pose2& robot, const Eigen::Vector2d& target,
                                                 int said_so_far) const {
  if (satisfied(robot, target) || said_so_far >= options_.max_directives) return std::nullopt;
  const std::uint64_t seed = mix(options_.seed, static_cast<std::uint64_t>(said_so_far));
  core::SplitMix64 eye(seed);
  const Seen s = look(robot, target, options_.perception_noise, eye);
  // The first of the person's choices that does not end at an obstacle: as planned, all the way,
  // then ever shorter stages. Each choice draws its roundings from the same seed.
  Directive first;
  for (double short_by : {options_.stage_short, 0.0, 1.5, 2.0, 2.5}) {
    LeaderOptions o = options_;
    o.stage_short = short_by;
    if (short_by == 0.0) o.stage_distance = 1e9;
    core::SplitMix64 r(seed ^ 0xD1B54A32D192ED03ull);
    const Directive d = directiveFor(s, o, r);
    if (first.steps.empty()) first = d;
    if (endsClear(robot, d, options_)) return d;
  }
  return first;  // nothing clear: the planner will move the goal
}

std::optional<Utterance> SimulatedLeader::next(const geometry::Pose2& robot, const Eigen::Vector2d& target,
                                               int said_so_far) const {
  std::optional<Directive> d = decide(robot, target, said_so_far);
  if (!d) return std::nullopt;
  const std::uint64_t words_seed = mix(options_.seed ^ 0xA5A5A5A5ull, static_cast<std::uint64_t>(said_so_far));
  return Utterance{dlm::synthetic::speak(*d, options_.style, words_seed), *d};
}

}  // namespace s2t::guidance
