#include "planning/planner_plugin.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include "dlm/model/directive_model.h"
#include "maps/map_error.h"
#include "planning/dlm_planner.h"
#include "planning/src/stopwatch.h"

namespace s2t::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using detail::Clock;
using detail::msSince;

PlanResult failure(PlanResult r, PlanStatus status, std::string error) {
  r.status = status;
  r.error = std::move(error);
  r.path.clear();
  return r;
}

Clock::time_point deadlineOf(const PlanRequest& request, Clock::time_point started) {
  if (request.deadline) return *request.deadline;
  return started + std::chrono::microseconds(static_cast<long long>(std::max(0.0, request.timeout_s) * 1e6));
}

// Robot frame (origin implicit) -> world frame at the start, start first.
geometry::Path2 toWorld(const geometry::Pose2& start, const geometry::Path2& local) {
  geometry::Path2 out{start};
  const geometry::Path2 w = geometry::compose(start, local);
  out.insert(out.end(), w.begin(), w.end());
  return geometry::unwrapHeadings(out);  // compose wraps; the contract is continuous headings
}

// No map: free space around the start, large enough for every sample.
std::shared_ptr<const World> worldOf(const PlanRequest& request, const std::vector<geometry::Path2>& reach) {
  if (request.map) return request.map;
  if (!request.map_file.empty()) return World::load(request.map_file);
  double half = 12.0;
  for (const auto& path : reach)
    for (const auto& p : path)
      if (geometry::isFinite(p))
        half = std::max({half, std::abs(p.x - request.start.x) + 2.0, std::abs(p.y - request.start.y) + 2.0});
  return World::freeSpace(request.start, 2.0 * std::min(half, 100.0));
}

ob::ScopedState<ob::SE2StateSpace> stateOf(const ob::StateSpacePtr& space, const geometry::Pose2& p) {
  ob::ScopedState<ob::SE2StateSpace> s(space);
  s->setXY(p.x, p.y);
  s->setYaw(geometry::wrapAngle(p.theta));
  return s;
}

}  // namespace

std::optional<geometry::Pose2> nearestFreePose(const World& world, const geometry::Pose2& goal, const geometry::Pose2& towards,
                                           double margin, double max_distance) {
  // The distance field first: it is cheap, and rules out most candidates before FCL.
  auto good = [&](const geometry::Pose2& p) { return world.clearance()->clearance(p) >= margin && world.isFree(p); };
  // SE(2) distance: the position's plus the heading's, weighted by the body's
  // radius, so a small turn is not traded for a long way round (or the reverse).
  const double radius = world.robot().boundingRadius();
  const double step = world.resolution();
  const double facing = std::atan2(towards.y - goal.y, towards.x - goal.x);
  std::optional<geometry::Pose2> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (double r = 0.0; r <= max_distance + 1e-9 && r < best_cost; r += step) {
    // Around the ring, the direction facing `towards` first, then alternately either side.
    const int around = r == 0.0 ? 1 : std::max(1, static_cast<int>(std::ceil(2 * M_PI * r / step)));
    for (int k = 0; k < around; ++k) {
      const double a = facing + (k % 2 ? 1 : -1) * ((k + 1) / 2) * (2 * M_PI / around);
      for (double turn : {0.0, 0.26, -0.26, 0.52, -0.52, 0.79, -0.79, 1.57, -1.57, 3.14}) {
        const double cost = r + radius * std::abs(turn);
        if (cost >= best_cost) continue;
        const geometry::Pose2 p{goal.x + r * std::cos(a), goal.y + r * std::sin(a), goal.theta + turn};
        if (good(p)) {
          best = p;
          best_cost = cost;
        }
      }
    }
  }
  return best;
}

PlanResult planWithPrior(const PlanRequest& request, const RobotFramePrior& prior) {
  const auto started = Clock::now();
  const auto deadline = deadlineOf(request, started);
  PlanResult r;
  r.command = request.command;
  r.standardized = prior.standardized;
  r.ignored_words = prior.ignored_words;
  r.start = request.start;
  if (!geometry::isFinite(request.start)) return failure(r, PlanStatus::kBadRequest, "the start pose is not finite");

  r.prior = toWorld(request.start, prior.consensus);
  for (const auto& s : prior.samples) r.samples.push_back(toWorld(request.start, s));
  r.command_goal = r.goal = r.prior.back();
  for (const auto& p : r.prior)
    if (!geometry::isFinite(p)) return failure(r, PlanStatus::kBadModel, "the model produced a non-finite pose");

  std::shared_ptr<const World> world;
  try {
    std::vector<geometry::Path2> reach = r.samples;
    reach.push_back(r.prior);
    world = worldOf(request, reach);
  } catch (const maps::MapError& e) {
    return failure(r, PlanStatus::kBadMap, e.what());
  } catch (const std::exception& e) {
    return failure(r, PlanStatus::kBadMap, std::string("map: ") + e.what());
  }
  if (!world->area().contains({request.start.x, request.start.y}))
    return failure(r, PlanStatus::kBadRequest, "the start lies outside the map's area");

  if (world->checker().inCollision(request.start))
    return failure(r, PlanStatus::kStartInCollision, "the robot's body at the start overlaps an obstacle");

  const double margin = std::max(request.options.projection.margin, world->resolution());
  if (!world->isFree(r.goal)) {
    const auto moved = nearestFreePose(*world, r.goal, request.start, margin, request.options.max_goal_adjustment);
    if (!moved)
      return failure(r, PlanStatus::kNoPath,
                     "the goal is inside an obstacle and no free pose lies within " +
                         std::to_string(request.options.max_goal_adjustment) + " m of it");
    r.goal = *moved;
    r.goal_adjusted = true;
  }

  if (r.prior.size() == 1) {  // "stop": the empty motion
    r.path = r.prior;
    r.prior_was_free = true;
  } else {
    const ob::SpaceInformationPtr si = makeSpaceInformation(world, request.options.verify_step);
    og::SimpleSetup setup(si);
    setup.setStartAndGoalStates(stateOf(si->getStateSpace(), request.start), stateOf(si->getStateSpace(), r.goal),
                                request.options.goal_tolerance);
    DlmPlannerOptions o;
    o.sampler = request.options.sampler;
    o.sampler.seed = request.seed * 7919 + 17;
    o.projection = request.options.projection;
    o.projection.cancel = request.cancel;
    o.projection.deadline = deadline;
    o.waypoint_step = request.options.waypoint_step;
    o.verify_step = request.options.verify_step;
    auto planner = std::make_shared<DlmPlanner>(si, world, o);
    planner->setPrior(r.prior, r.samples);
    setup.setPlanner(planner);
    const std::atomic<bool>* cancel = request.cancel;
    const ob::PlannerTerminationCondition ptc(
        [deadline, cancel] { return Clock::now() > deadline || (cancel && cancel->load()); });
    const ob::PlannerStatus status = setup.solve(ptc);
    const DlmPlannerReport& report = planner->report();
    r.timings.planning_ms = report.planning_ms;
    r.timings.optimization_ms = report.optimization_ms;
    r.timings.verification_ms = report.verification_ms;
    r.prior_was_free = report.prior_was_free;
    r.projection = report.projection;
    r.optimizer_iterations = report.iterations;
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      r.timings.total_ms = msSince(started);
      if (cancel && cancel->load()) return failure(r, PlanStatus::kCancelled, "cancelled");
      if (Clock::now() > deadline)
        return failure(r, PlanStatus::kTimedOut, "the deadline passed before a path was found");
      return failure(r, PlanStatus::kNoPath, "no collision-free path to the goal");
    }
    r.path = report.path;
  }
  r.min_clearance = std::numeric_limits<double>::infinity();
  for (const auto& p : geometry::densify(r.path, request.options.verify_step, world->robot().boundingRadius()))
    r.min_clearance = std::min(r.min_clearance, world->clearance()->clearance(p));
  r.status = r.goal_adjusted ? PlanStatus::kGoalAdjusted : PlanStatus::kOk;
  r.timings.total_ms = msSince(started);
  return r;
}

PlanResult plan(const PlanRequest& request) {
  const auto started = Clock::now();
  PlanResult r;
  r.command = request.command;
  r.start = request.start;
  if (request.samples < 1) return failure(r, PlanStatus::kBadRequest, "the sample count must be positive");
  if (!geometry::isFinite(request.start)) return failure(r, PlanStatus::kBadRequest, "the start pose is not finite");
  std::shared_ptr<const dlm::model::DirectiveModel> model = request.model;
  if (!model) {
    try {
      model = dlm::model::DirectiveModel::load(request.model_file);
    } catch (const std::exception& e) {
      return failure(r, PlanStatus::kBadModel, e.what());
    }
  }
  dlm::model::SampleOptions so;
  so.samples = request.samples;
  so.seed = request.seed;
  so.ddim_steps = request.options.ddim_steps;
  const auto t0 = Clock::now();
  dlm::model::MotionSamples m;
  try {
    m = model->sample(request.command, so);
  } catch (const std::exception& e) {
    return failure(r, PlanStatus::kBadModel, std::string("the model failed: ") + e.what());
  }
  const double dlm_ms = msSince(t0);
  r.standardized = m.standardized;
  r.ignored_words = m.ignored_words;
  if (!m.ok()) {
    r.timings.dlm_ms = dlm_ms;
    r.timings.total_ms = msSince(started);
    return failure(r, PlanStatus::kNotAMotion, m.message.empty() ? "the command has no motion meaning" : m.message);
  }
  PlanRequest rest = request;
  if (!rest.deadline) rest.deadline = deadlineOf(request, started);
  r = planWithPrior(rest, {m.samples, m.consensus, m.standardized, m.ignored_words});
  r.timings.dlm_ms = dlm_ms;
  r.timings.total_ms = msSince(started);
  return r;
}

std::string toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kGoalAdjusted:
      return "goal adjusted";
    case PlanStatus::kNotAMotion:
      return "not a motion";
    case PlanStatus::kStartInCollision:
      return "start in collision";
    case PlanStatus::kNoPath:
      return "no path";
    case PlanStatus::kTimedOut:
      return "timed out";
    case PlanStatus::kCancelled:
      return "cancelled";
    case PlanStatus::kBadMap:
      return "bad map";
    case PlanStatus::kBadModel:
      return "bad model";
    case PlanStatus::kBadRequest:
      return "bad request";
  }
  return "unknown";
}

}  // namespace s2t::planning
