#include "guidance/trial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/random.h"
#include "dlm/synthetic/leader.h"
#include "planning/world.h"

namespace s2t::guidance {
namespace {

using maps::Obstacle;
using maps::Scenario;
using Vec = Eigen::Vector2d;
using geometry::kPi;
constexpr double kEdge = 0.8;         // m the robot and targets keep from the area's edge
constexpr double kObstacleGap = 1.0;  // m the start and targets keep from any obstacle's outline
constexpr int kAttempts = 2000;
constexpr double kImplicitSpread = 0.1;  // rad
constexpr double kImplicitSlack = 0.15;  // m

constexpr std::uint64_t kSeedStream = 0x9FB21C651E98DF25ull;  // this file's draws (core::mixSeed)

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return core::mixSeed(a, b, kSeedStream);
}

Vec pointIn(const geometry::Area& a, core::SplitMix64& r) {
  return {r.uniform(a.min.x() + kEdge, a.max.x() - kEdge), r.uniform(a.min.y() + kEdge, a.max.y() - kEdge)};
}

bool inside(const geometry::Area& a, const Vec& p, double margin) {
  return p.x() >= a.min.x() + margin && p.x() <= a.max.x() - margin && p.y() >= a.min.y() + margin &&
         p.y() <= a.max.y() - margin;
}

// A point `lo`..`hi` m from `from`, inside the area, in a random direction.
bool pointNear(const geometry::Area& a, const Vec& from, double lo, double hi, core::SplitMix64& r, Vec* out) {
  const double d = r.uniform(lo, hi), b = r.uniform(-kPi, kPi);
  *out = from + d * Vec(std::cos(b), std::sin(b));
  return inside(a, *out, kEdge);
}

// The obstacle's farthest outline point from its centre: keeps it inside the area.
double reach(const Obstacle& o) {
  return o.shape == Obstacle::Shape::kCylinder ? o.radius : 0.5 * o.size.norm();
}

bool crosses(const Obstacle& o, const Vec& a, const Vec& b) {
  for (int i = 0; i <= 200; ++i)
    if (o.containsXY(a + (b - a) * (i / 200.0))) return true;
  return false;
}

// Obstacles moved along the start-target line, at `fractions` of it, offset
// sideways by up to `offsets` m, the long side across the line; shapes kept.
bool placeBetween(Scenario& s, const Vec& a, const Vec& b, const std::vector<double>& fractions,
                  const std::vector<double>& offsets, bool random_yaw, core::SplitMix64& r) {
  const Vec along = (b - a).normalized(), across(-along.y(), along.x());
  const double line_yaw = std::atan2(along.y(), along.x());
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    Obstacle& o = s.obstacles[i];
    const double f = fractions[std::min(i, fractions.size() - 1)];
    const double off = offsets[std::min(i, offsets.size() - 1)];
    const Vec c = a + f * (b - a) + r.uniform(-off, off) * across;
    o.pose.x = c.x();
    o.pose.y = c.y();
    o.pose.theta = random_yaw ? r.uniform(-kPi, kPi) : line_yaw;
    if (!inside(s.area, c, reach(o) + 0.05)) return false;
  }
  for (const Obstacle& o : s.obstacles)
    for (const Vec& p : std::vector<Vec>{a, b})
      if (o.signedDistanceXY(p) < kObstacleGap) return false;
  return std::any_of(s.obstacles.begin(), s.obstacles.end(), [&](const Obstacle& o) { return crosses(o, a, b); });
}

bool tryLayout(Scenario& s, core::SplitMix64& r) {
  const Vec start = pointIn(s.area, r);
  s.start = {start.x(), start.y(), r.uniform(-kPi, kPi)};
  Vec t1, t2;
  switch (trialKindOf(s)) {
    case TrialKind::kTwoTargetsClear:
      if (!pointNear(s.area, start, 2.5, 5.5, r, &t1) || !pointNear(s.area, t1, 2.5, 5.5, r, &t2)) return false;
      s.targets = {t1, t2};
      return true;
    case TrialKind::kSingleTargetImplicit: {
      // The person walks off about N half metres ahead of, beside or behind the robot and stands
      // there, within kImplicitSpread of the direction and kImplicitSlack of the distance they meant:
      // the words name only those four places, and people pace a distance they then say.
      const double bearing = s.start.theta + r.below(4) * (kPi / 2) + r.uniform(-kImplicitSpread, kImplicitSpread);
      const double meant = 0.5 * double(3 + r.below(6));  // 1.5 .. 4 m
      t1 = start + (meant + r.uniform(-kImplicitSlack, kImplicitSlack)) * Vec(std::cos(bearing), std::sin(bearing));
      s.targets = {t1};
      return inside(s.area, t1, kEdge);
    }
    case TrialKind::kSingleTargetOneObstacle:
    case TrialKind::kSingleTargetLateObstacle:  // the same layout; the box is hidden in the file
      if (!pointNear(s.area, start, 4.0, 6.5, r, &t1)) return false;
      s.targets = {t1};
      return placeBetween(s, start, t1, {0.5}, {0.15}, false, r);
    case TrialKind::kSingleTargetThreeObstacles:
      if (!pointNear(s.area, start, 5.0, 7.0, r, &t1)) return false;
      s.targets = {t1};
      return placeBetween(s, start, t1, {0.25, 0.5, 0.75}, {0.6, 0.2, 0.6}, true, r);
    default:
      if (!pointNear(s.area, start, 2.5, 6.5, r, &t1)) return false;
      s.targets = {t1};
      return s.obstacles.empty() || std::all_of(s.obstacles.begin(), s.obstacles.end(), [&](const Obstacle& o) {
               return o.signedDistanceXY(start) >= kObstacleGap && o.signedDistanceXY(t1) >= kObstacleGap;
             });
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void summarise(TrialStats& st) {
  std::vector<double> errors, replan_ms;
  st.min_clearance_m = std::numeric_limits<double>::infinity();
  for (const TrialSession& run : st.runs) {
    const SessionResult& s = run.result;
    errors.push_back(s.meanError());
    st.successes += s.success;
    st.collisions += s.collision;
    for (const Leg& l : s.legs) st.failed_plans += !l.collision && l.executed.empty() ? 1 : 0;
    st.mean_directives += s.directives();
    st.mean_planning_s += s.planningSeconds();
    st.mean_driving_s += s.drivingSeconds();
    st.mean_replans += s.replans;
    st.sessions_with_replans += s.replans > 0;
    st.mean_stops += s.stops;
    st.min_clearance_m = std::min(st.min_clearance_m, s.min_clearance);
    for (const Leg& l : s.legs)
      for (const Replan& r : l.replans) replan_ms.push_back(r.latency_ms);
  }
  st.median_replan_ms = median(replan_ms);
  st.mean_replans /= std::max<std::size_t>(st.runs.size(), 1);
  st.mean_stops /= std::max<std::size_t>(st.runs.size(), 1);
  const double n = std::max<std::size_t>(st.runs.size(), 1);
  for (double e : errors) st.mean_error_m += e / n;
  st.median_error_m = median(errors);
  st.max_error_m = errors.empty() ? 0 : *std::max_element(errors.begin(), errors.end());
  st.mean_directives /= n;
  st.mean_planning_s /= n;
  st.mean_driving_s /= n;
}

}  // namespace

LeaderMode modeFor(TrialKind kind) {
  return kind == TrialKind::kSingleTargetImplicit ? LeaderMode::kImplicit : LeaderMode::kExplicit;
}

Scenario layOut(const Scenario& scenario, std::uint64_t seed) {
  core::SplitMix64 r(mix(seed, 0));
  for (int i = 0; i < kAttempts; ++i) {
    Scenario s = scenario;
    if (tryLayout(s, r)) return s;
  }
  throw std::runtime_error("guidance::layOut: no layout of '" + scenario.name + "' fits its area");
}

TrialStats runTrial(const Scenario& scenario, std::shared_ptr<const dlm::model::DirectiveModel> model,
                    const TrialOptions& options) {
  if (!model) throw std::invalid_argument("guidance::runTrial: null model");
  const std::vector<dlm::synthetic::LeaderStyle> styles = dlm::synthetic::testLeaders();
  TrialStats st;
  st.scenario = scenario.name;
  st.kind = trialKindOf(scenario);
  st.sessions = options.sessions;
  st.success_radius = options.leader.success_radius;
  for (int i = 0; i < options.sessions; ++i) {
    const std::uint64_t seed = mix(options.seed, static_cast<std::uint64_t>(i) + 1);
    TrialSession run;
    run.layout = layOut(scenario, seed);
    LeaderOptions leader = options.leader;
    leader.style = styles[static_cast<std::size_t>(i) % styles.size()];
    leader.mode = modeFor(trialKindOf(scenario));
    leader.obstacles = run.layout.obstacles;
    leader.seed = mix(seed, 1);
    SessionOptions session = options.session;
    session.seed = mix(seed, 2);
    run.leader = leader.style.name;
    std::shared_ptr<const octomap::OcTree> map;
    const bool hidden = std::any_of(run.layout.obstacles.begin(), run.layout.obstacles.end(),
                                    [](const maps::Obstacle& o) { return o.hidden; });
    if (hidden && session.execution.mode == Execution::kRobot)
      map = maps::buildOcTree(run.layout, maps::ObstacleSet::kKnownAtStart);
    run.result = runGuidedSession(planning::World::fromScenario(run.layout), model, run.layout.start,
                                  run.layout.targets, leader, session, map);
    st.runs.push_back(std::move(run));
  }
  summarise(st);
  return st;
}

}  // namespace s2t::guidance
