#include "guidance/src/robot_execution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/random.h"
#include "guidance/approach_observer.h"
#include "guidance/collision_monitor.h"
#include "maps/range_sensor.h"
#include "planning/reanchor.h"

namespace s2t::guidance {
namespace {

constexpr double kDenseStep = 0.05;  // m between the poses whose clearance is watched
// A robot plans to stop no nearer an obstacle than this many sigma of its pose estimate's error
// (PlannerOptions::goal_clearance): a goal 2 cm from a box, kept as asked, was touched on
// arriving, or by the turn that followed.
constexpr double kGoalSigmas = 3.0;
// s: the drift observer's time constant (approach_observer.h). Without the observer the monitor
// let the drift carry the body into a box in 6 of 360 sessions of dlm-scenario's obstacle
// scenarios (three boxes, a late box, one box; seeds 0-5) with the model of 2026-12-22 (md5
// 4a999ea4...) and 9 with the long-coverage one; with it 5 and 2, at 1.4 and 1.6 points less
// success (docs/RESULTS.md, 2026-12-24).
constexpr double kDriftTimeConstant = 0.5;

constexpr std::uint64_t kSeedStream = 0x632BE59BD9B4E019ull;  // this file's draws (core::mixSeed)

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return core::mixSeed(a, b, kSeedStream);
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::shared_ptr<const planning::World> worldOf(const octomap::OcTree& map, const planning::World& truth) {
  return planning::World::fromOcTree(std::make_shared<const octomap::OcTree>(map), truth.robot(), truth.area(),
                                     truth.scenario());
}

// What the robot watches along the path it follows: dense poses and their clearance when planned.
struct Watched {
  geometry::Path2 poses;
  std::vector<double> clearance;
  std::size_t progress = 0;
};

Watched watch(const geometry::Path2& path, const planning::World& known) {
  Watched w;
  w.poses = geometry::densify(path, kDenseStep, known.robot().boundingRadius());
  for (const geometry::Pose2& p : w.poses) w.clearance.push_back(known.clearance()->clearance(p));
  return w;
}

// Ipopt's own wall-clock limit would let the machine's load change a plan, and so the session;
// its iteration limit and the plan's generous timeout bound a solve instead.
SessionOptions deterministic(SessionOptions o) {
  o.plan.projection.time_limit_s = std::max(o.plan.projection.time_limit_s, o.plan_timeout_s);
  o.plan.goal_clearance = std::max(o.plan.goal_clearance, kGoalSigmas * o.execution.localization.position_m);
  return o;
}

// How much of `wanted` the robot drives with `driven`, in [0, 1]: how fast the reference may advance.
double drivenFraction(const VelocityCommand& driven, const VelocityCommand& wanted) {
  if (std::abs(wanted.v) > 1e-3) return std::clamp(std::abs(driven.v) / std::abs(wanted.v), 0.0, 1.0);
  if (std::abs(wanted.omega) > 1e-3) return std::clamp(std::abs(driven.omega) / std::abs(wanted.omega), 0.0, 1.0);
  return 1.0;
}

// Why the robot should re-plan now, or "" (the stray, clearance and map conditions of execution.h).
std::string replanReason(Watched& watched, const geometry::Pose2& estimate, bool map_changed,
                         const planning::World& known, const SessionOptions& options) {
  const ExecutionOptions& x = options.execution;
  const double margin = std::max(options.plan.safety_margin, 0.0);
  const constraints::FootprintClearance& clearance = *known.clearance();
  watched.progress = planning::nearestPose(watched.poses, estimate, watched.progress, known.robot().boundingRadius());
  const std::size_t k = watched.progress;
  if (geometry::distance(watched.poses[k], estimate) > x.stray_distance) return "strayed";
  if (clearance.clearance(estimate) < std::min(margin, watched.clearance[k]) - x.clearance_slack) return "clearance";
  if (map_changed)
    for (std::size_t j = k; j < watched.poses.size(); ++j)
      if (clearance.clearance(watched.poses[j]) < std::min(margin, watched.clearance[j]) - x.clearance_slack)
        return "obstacle ahead";
  return "";
}

}  // namespace

GuidedSession::Robot::Robot(std::shared_ptr<const planning::World> world, std::shared_ptr<const octomap::OcTree> map,
                            std::shared_ptr<const dlm::model::DirectiveModel> model, const SessionOptions& options,
                            const geometry::Pose2& start, std::uint64_t seed)
    : world_(std::move(world)),
      model_(std::move(model)),
      options_(deterministic(options)),
      base_(start, options.execution.limits, options.execution.actuation, mix(seed, 1)),
      localization_(options.execution.localization, mix(seed, 2)) {
  if (map) {
    map_ = std::make_shared<octomap::OcTree>(*map);
    known_ = worldOf(*map_, *world_);
  } else {
    known_ = world_;
  }
  planner_ = std::make_unique<planning::Planner>(known_, model_, options_.plan);
}

bool GuidedSession::Robot::sense(const geometry::Pose2& estimate) {
  if (!map_ || !options_.execution.sense) return false;
  const maps::RangeSensorOptions& o = options_.execution.sensor;
  // The scan is registered where it was taken: the map is as right as the sensor, and only the
  // controller's estimate is wrong. (Registered at the estimate, every scan would smear the
  // obstacles by the estimate's error and rebuild the map each time for voxels that are not there.)
  (void)estimate;
  const maps::RangeScan scan = maps::scanOcTree(*world_->tree(), base_.pose(), world_->robot(), o);
  if (maps::integrateScan(*map_, scan, o.range, options_.execution.surface_depth) == 0) return false;
  known_ = worldOf(*map_, *world_);
  planner_ = std::make_unique<planning::Planner>(known_, model_, options_.plan);
  return true;
}

planning::PlanResult GuidedSession::Robot::replan(const planning::PlanResult& plan, const std::string& reason,
                                                  const geometry::Pose2& estimate, std::size_t& prior_progress,
                                                  Leg& leg, std::uint64_t seed) {
  Replan r;
  r.time_s = leg.driving_s;
  r.reason = reason;
  r.at = estimate;
  planning::PlanQuery q;
  q.command = plan.command;
  q.start = estimate;
  q.timeout_s = options_.plan_timeout_s;
  q.seed = mix(seed, leg.replans.size());
  const auto t0 = std::chrono::steady_clock::now();
  planning::PlanResult next = planner_->planWithPrior(q, planning::reanchorPrior(plan, estimate, prior_progress));
  r.latency_ms = msSince(t0);
  r.status = next.status;
  leg.planning_s += r.latency_ms / 1000.0;
  if (next.ok()) r.path = next.path;
  leg.replans.push_back(std::move(r));
  return next;
}

void GuidedSession::Robot::drive(const planning::PlanResult& plan, Leg& leg, std::uint64_t seed) {
  const ExecutionOptions& x = options_.execution;
  const double dt = 1.0 / x.control_hz;
  const int check_every = std::max(1, static_cast<int>(std::lround(x.control_hz / x.check_hz)));
  TrackerOptions to = x.tracker;
  to.speed = std::min(options_.speed, x.limits.max_speed);
  to.turn_rate = std::min(options_.turn_rate, x.limits.max_turn_rate);
  to.acceleration = std::min(to.acceleration, x.limits.max_acceleration);
  const CollisionMonitor monitor(x.monitor, x.limits);
  const double radius = world_->robot().boundingRadius();

  auto tracker = std::make_unique<PathTracker>(plan.path, to);
  Watched watched = watch(plan.path, *known_);
  std::size_t prior_progress = 0;
  double t = 0, overtime = tracker->duration() + to.settle_s + x.max_overtime_s;
  leg.executed = {base_.pose()};
  // The monitor's clearances are the body's on the robot's map, as its range sensor sees them
  // (collision_monitor.h: the body frame, no estimate error); the observer learns the drift.
  ApproachObserver drift(kDriftTimeConstant, x.actuation.correlation_s);
  const auto step = [&](double v, double omega) {
    const geometry::Pose2 before = base_.pose();
    const double predicted =
        monitor.predictedClearance(*known_->clearance(), before, base_.speed(), base_.turnRate(), {v, omega}, dt);
    base_.step(v, omega, dt);
    const bool moving = std::abs(base_.speed()) > 1e-3 || std::abs(base_.turnRate()) > 1e-3;
    drift.update(predicted, known_->clearance()->clearance(base_.pose()), dt, moving);
    leg.executed.push_back(base_.pose());
    leg.driving_s += dt;
    if (!world_->checker().checkPath({before, base_.pose()}, options_.check_step).collision_free) leg.collision = true;
  };
  // A real base brakes to a stand before the next command (at most 5 s: the limits stop it sooner).
  const auto brake = [&] {
    for (int i = 0; !leg.collision && i < 100 && (std::abs(base_.speed()) > 1e-3 || std::abs(base_.turnRate()) > 1e-3);
         ++i)
      step(0.0, 0.0);
  };
  bool stepped = true;  // false right after a re-plan: no time has passed since the last estimate
  for (int i = 0; !leg.collision; ++i) {
    geometry::Pose2 estimate = stepped ? localization_.estimate(base_.pose(), dt) : localization_.current(base_.pose());
    stepped = true;
    if (tracker->done(estimate, t) || t > overtime) break;
    const bool may_replan = x.replan && static_cast<int>(leg.replans.size()) < x.max_replans;
    std::string reason;
    if (i % check_every == 0 && i > 0) {
      const bool changed = sense(estimate);
      if (may_replan) reason = replanReason(watched, estimate, changed, *known_, options_);
    }
    if (reason.empty()) {
      const VelocityCommand c = tracker->command(estimate, t);
      watched.progress = planning::nearestPose(watched.poses, estimate, watched.progress, radius);
      if (!monitor.mustStop(*known_->clearance(), base_.pose(), base_.speed(), base_.turnRate(), c, dt,
                            watched.clearance[watched.progress], drift.approachRate())) {
        step(c.v, c.omega);
        t += dt;
        continue;
      }
      // The command would leave no room to stop: brake along the arc for this step, the reference
      // waiting for the robot (its clock runs at the fraction of the command the robot drives).
      if (std::abs(base_.speed()) > 1e-3 || std::abs(base_.turnRate()) > 1e-3) {
        const VelocityCommand b = monitor.brakingCommand(base_.speed(), base_.turnRate(), dt);
        step(b.v, b.omega);
        t += dt * drivenFraction(b, c);
        continue;
      }
      // Standing, and the command still brings the body nearer: re-plan from here (or, when
      // re-planning is off or used up, or the monitor stopped the robot often, end the leg).
      if (++leg.stops > x.max_stops || !may_replan) break;
      reason = "stopped";
    }
    const planning::PlanResult next = replan(plan, reason, estimate, prior_progress, leg, seed);
    stepped = false;
    if (next.ok()) {
      tracker = std::make_unique<PathTracker>(next.path, to);
      watched = watch(next.path, *known_);
      t = 0;
      overtime = tracker->duration() + to.settle_s + x.max_overtime_s;
    } else if (reason == "obstacle ahead" || reason == "stopped") {
      break;  // nothing safe to follow: stop here
    }
  }
  brake();
}

}  // namespace s2t::guidance
