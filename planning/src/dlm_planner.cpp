#include "planning/dlm_planner.h"

#include "planning/src/stopwatch.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace s2t::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using detail::Clock;
using detail::msSince;

geometry::Pose2 poseOf(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

// Consecutive (near-)duplicates add variables and nothing else.
geometry::Path2 withoutDuplicates(const geometry::Path2& path) {
  geometry::Path2 out;
  for (const auto& p : path)
    if (out.empty() || geometry::distance(out.back(), p) > 1e-4 || geometry::angularDistance(out.back(), p) > 1e-4)
      out.push_back(p);
  return out;
}

bool sameGoal(const geometry::Pose2& a, const geometry::Pose2& b) {
  return geometry::distance(a, b) < 1e-6 && geometry::angularDistance(a, b) < 1e-6;
}

// The prior bent to end at `goal` (an adjusted goal): the end's offset is
// blended in smoothly along the arc length, so the reference keeps the prior's
// shape instead of running into the obstacle and jumping to the goal.
geometry::Path2 bendToGoal(const geometry::Path2& prior, const geometry::Pose2& goal) {
  std::vector<double> s(prior.size(), 0.0);
  for (std::size_t i = 1; i < prior.size(); ++i) s[i] = s[i - 1] + geometry::distance(prior[i - 1], prior[i]);
  const geometry::Pose2& end = prior.back();
  const double dx = goal.x - end.x, dy = goal.y - end.y, dtheta = goal.theta - end.theta;
  geometry::Path2 out = prior;
  for (std::size_t i = 1; i < out.size(); ++i) {
    const double t = s.back() > 0 ? s[i] / s.back() : double(i) / double(out.size() - 1);
    const double w = t * t * (3 - 2 * t);
    out[i].x += w * dx;
    out[i].y += w * dy;
    out[i].theta += w * dtheta;
  }
  out.back() = goal;
  return out;
}

}  // namespace

ob::SpaceInformationPtr makeSpaceInformation(const std::shared_ptr<const World>& world, double step) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, world->area().min.x());
  bounds.setLow(1, world->area().min.y());
  bounds.setHigh(0, world->area().max.x());
  bounds.setHigh(1, world->area().max.y());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([world](const ob::State* s) { return world->isFree(poseOf(s)); });
  si->setStateValidityCheckingResolution(step / space->getMaximumExtent());
  si->setup();
  return si;
}

geometry::Path2 toPath(const std::vector<ob::State*>& states) {
  geometry::Path2 out;
  for (const ob::State* s : states) {
    geometry::Pose2 p = poseOf(s);
    if (!out.empty()) p.theta = out.back().theta + geometry::wrapAngle(p.theta - out.back().theta);
    out.push_back(p);
  }
  return out;
}

DlmPlanner::DlmPlanner(const ob::SpaceInformationPtr& si, std::shared_ptr<const World> world, DlmPlannerOptions options)
    : ob::Planner(si, "DLM"), world_(std::move(world)), options_(std::move(options)) {
  specs_.approximateSolutions = false;
  specs_.directed = true;
}

DlmPlanner::~DlmPlanner() = default;

void DlmPlanner::setPrior(geometry::Path2 prior, std::vector<geometry::Path2> samples) {
  prior_ = geometry::unwrapHeadings(prior);
  samples_ = std::move(samples);
}

void DlmPlanner::clear() {
  ob::Planner::clear();
  report_ = {};
}

geometry::Path2 DlmPlanner::runOmpl(const geometry::Pose2& start, const geometry::Pose2& goal,
                                const ob::PlannerTerminationCondition& ptc) {
  // An inner space, so the prior sampler never leaks into the caller's problem.
  const ob::SpaceInformationPtr outer = si_;
  auto space = std::make_shared<ob::SE2StateSpace>();
  space->setBounds(outer->getStateSpace()->as<ob::SE2StateSpace>()->getBounds());
  if (options_.use_prior_sampler) {
    auto tube = std::make_shared<std::vector<geometry::Path2>>(samples_);
    if (!prior_.empty()) tube->push_back(prior_);
    space->setStateSamplerAllocator(priorSamplerAllocator(tube, options_.sampler));
  }
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(outer->getStateValidityChecker());
  si->setStateValidityCheckingResolution(outer->getStateValidityCheckingResolution());
  si->setup();
  ob::ScopedState<ob::SE2StateSpace> s(space), g(space);
  s->setXY(start.x, start.y);
  s->setYaw(geometry::wrapAngle(start.theta));
  g->setXY(goal.x, goal.y);
  g->setYaw(geometry::wrapAngle(goal.theta));
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g, 1e-6);
  og::RRTConnect rrt(si);
  rrt.setProblemDefinition(pdef);
  rrt.setup();
  if (rrt.solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION) return {};
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  geometry::Path2 out = toPath(path->getStates());
  // Continue the headings from the start's own (continuous) value.
  const double offset = start.theta - out.front().theta;
  for (auto& p : out) p.theta += offset;
  return out;
}

geometry::Path2 DlmPlanner::project(const geometry::Path2& reference, const geometry::Path2& guess,
                                const ob::PlannerTerminationCondition& ptc) {
  const constraints::TrajectoryProjection projection(world_->clearance());
  const double radius = world_->robot().boundingRadius();
  const geometry::Path2 dense =
      geometry::unwrapHeadings(geometry::densify(withoutDuplicates(reference), options_.waypoint_step, radius));
  constraints::ProjectionOptions o = options_.projection;
  o.bounds = world_->area();
  o.should_stop = [&ptc] { return static_cast<bool>(ptc); };
  o.margin = std::max(o.margin, world_->resolution());
  geometry::Path2 seed = guess;
  for (int attempt = 0; attempt < 2 && !ptc; ++attempt) {
    auto t0 = Clock::now();
    const constraints::ProjectionResult r = projection.project(dense, seed, o);
    report_.optimization_ms += msSince(t0);
    report_.iterations += r.iterations;
    report_.projection = r.status;
    if (r.path.empty()) break;
    t0 = Clock::now();
    const bool free = r.ok() && world_->checker().checkPath(r.path, options_.verify_step).collision_free;
    report_.verification_ms += msSince(t0);
    if (free) return r.path;
    // Between poses the body may still clip a corner: a wider margin covers it.
    o.margin *= 1.6;
    if (r.ok()) seed = r.path;
  }
  return {};
}

ob::PlannerStatus DlmPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  report_ = {};
  const ob::State* start_state = pis_.nextStart();
  const ob::State* goal_state = pis_.nextGoal(ptc);
  if (!start_state) return ob::PlannerStatus::INVALID_START;
  if (!goal_state) return ob::PlannerStatus::INVALID_GOAL;
  geometry::Pose2 start = poseOf(start_state), goal = poseOf(goal_state);
  if (!prior_.empty()) {
    // The prior's headings are continuous; keep the ends on the prior's branch.
    start.theta = prior_.front().theta + geometry::wrapAngle(start.theta - prior_.front().theta);
    goal.theta = prior_.back().theta + geometry::wrapAngle(goal.theta - prior_.back().theta);
  }

  geometry::Path2 answer;
  if (options_.accept_free_prior && !prior_.empty() && sameGoal(prior_.back(), goal) &&
      sameGoal(prior_.front(), start)) {
    const auto t0 = Clock::now();
    // Inside the area as well: outside it the map knows nothing, and OMPL's bounds are the area.
    const bool inside = std::all_of(prior_.begin(), prior_.end(), [&](const geometry::Pose2& p) {
      return world_->area().contains({p.x, p.y});
    });
    const bool free = inside && world_->checker().checkPath(prior_, options_.verify_step).collision_free;
    report_.verification_ms += msSince(t0);
    if (free) {
      report_.prior_was_free = true;
      answer = prior_;
    }
  }
  if (answer.empty()) {
    auto t0 = Clock::now();
    report_.ompl_path = runOmpl(start, goal, ptc);
    report_.planning_ms = msSince(t0);
    if (report_.ompl_path.empty()) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
    geometry::Path2 reference = prior_;
    if (reference.empty()) {
      reference = report_.ompl_path;
    } else {
      reference.front() = start;
      if (!sameGoal(reference.back(), goal)) reference = bendToGoal(reference, goal);
    }
    answer = project(reference, report_.ompl_path, ptc);
    report_.projected = !answer.empty();
    if (answer.empty()) {
      // The OMPL path is valid at the motion checker's resolution; confirm it densely.
      t0 = Clock::now();
      if (world_->checker().checkPath(report_.ompl_path, options_.verify_step).collision_free)
        answer = report_.ompl_path;
      report_.verification_ms += msSince(t0);
    }
  }
  if (answer.empty()) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
  report_.path = answer;
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (const auto& p : answer) {
    ob::ScopedState<ob::SE2StateSpace> s(si_->getStateSpace());
    s->setXY(p.x, p.y);
    s->setYaw(geometry::wrapAngle(p.theta));
    path->append(s.get());
  }
  pdef_->addSolutionPath(path, false, 0.0, getName());
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace s2t::planning
