#include "planning/dlm_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "planning/safety_margin.h"
#include "planning/src/stopwatch.h"

namespace s2t::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using detail::Clock;
using detail::msSince;

// Consecutive (near-)duplicates add variables and nothing else.
geometry::Path2 withoutDuplicates(const geometry::Path2& path) {
  geometry::Path2 out;
  for (const auto& p : path)
    if (out.empty() || geometry::distance(out.back(), p) > 1e-4 || geometry::angularDistance(out.back(), p) > 1e-4)
      out.push_back(p);
  return out;
}

// m added to each level above the floor (not to its ramp near the ends): the dips between
// optimised poses, so the dense path keeps the level itself.
constexpr double kBetweenPoses = 0.008;
// Ipopt iterations for a level above the floor. Measured on the three-obstacle trials (seed 0,
// 59 solves at the safety margin with 300 allowed): median 36, 90th percentile 127, 57 done
// within 150. At 60, solves that would have kept the margin were cut off and the plan fell to a
// smaller one (a box then passed at 6 cm, and hit under the estimate's error).
constexpr int kUpperLevelIterations = 150;
// RRTConnect iterations OMPL searches among the poses that keep the safety margin before it
// searches among all free ones (runOmpl).
constexpr int kMarginSearchIterations = 1000;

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

DlmPlanner::DlmPlanner(const ob::SpaceInformationPtr& si, std::shared_ptr<const World> world, PlannerOptions options)
    : ob::Planner(si, "DLM"), world_(std::move(world)), options_(std::move(options)) {
  specs_.approximateSolutions = false;
  specs_.directed = true;
  declareParam<double>("tube_width", this, &DlmPlanner::setTubeWidth, &DlmPlanner::getTubeWidth, "0.:0.05:2.");
  declareParam<double>("heading_width", this, &DlmPlanner::setHeadingWidth, &DlmPlanner::getHeadingWidth,
                       "0.:0.05:3.2");
  declareParam<double>("tube_weight", this, &DlmPlanner::setTubeWeight, &DlmPlanner::getTubeWeight, "0.:0.05:1.");
  declareParam<double>("spread_gain", this, &DlmPlanner::setSpreadGain, &DlmPlanner::getSpreadGain, "0.:0.25:4.");
  declareParam<bool>("use_prior_sampler", this, &DlmPlanner::setUsePriorSampler, &DlmPlanner::getUsePriorSampler,
                     "0,1");
  declareParam<bool>("accept_free_prior", this, &DlmPlanner::setAcceptFreePrior, &DlmPlanner::getAcceptFreePrior,
                     "0,1");
  declareParam<double>("waypoint_step", this, &DlmPlanner::setWaypointStep, &DlmPlanner::getWaypointStep,
                       "0.01:0.01:0.5");
  declareParam<double>("verify_step", this, &DlmPlanner::setVerifyStep, &DlmPlanner::getVerifyStep, "0.005:0.005:0.1");
  declareParam<double>("margin", this, &DlmPlanner::setMargin, &DlmPlanner::getMargin, "0.:0.01:1.");
  declareParam<double>("margin_floor", this, &DlmPlanner::setMarginFloor, &DlmPlanner::getMarginFloor, "0.:0.01:0.5");
}

DlmPlanner::~DlmPlanner() = default;

void DlmPlanner::setPrior(geometry::Path2 prior, std::vector<geometry::Path2> samples, std::vector<double> spread) {
  prior_ = geometry::unwrapHeadings(prior);
  samples_ = std::move(samples);
  spread_ = std::move(spread);
}

void DlmPlanner::clear() {
  ob::Planner::clear();
  stats_ = {};
}

// OMPL's path seeds the projection, and is the answer when no projection passes the dense
// check: it is searched first among the poses that keep the safety margin (ramped from the
// ends' own clearance, as the projection's margins are: safety_margin.h), for a bounded number
// of iterations, so that a path squeezing past an obstacle is taken only where no wider one was
// found. Measured on guided sessions: a bare collision-free fallback passed boxes at 0-3 cm,
// closer than a robot's 2 cm estimate error allows.
geometry::Path2 DlmPlanner::runOmpl(const geometry::Pose2& start, const geometry::Pose2& goal,
                                    const ob::PlannerTerminationCondition& ptc) {
  const double margin = options_.safety_margin;
  if (margin > marginFloor(options_, *world_)) {
    const constraints::FootprintClearance& clearance = *world_->clearance();
    const double radius = world_->robot().boundingRadius();
    const double c_start = clearance.clearance(start), c_goal = clearance.clearance(goal);
    const auto apart = [radius](const geometry::Pose2& a, const geometry::Pose2& b) {
      return geometry::distance(a, b) + radius * std::abs(geometry::wrapAngle(a.theta - b.theta));
    };
    const auto keeps = [&](const geometry::Pose2& p) {
      return clearance.clearance(p) >= std::min({margin, c_start + apart(start, p), c_goal + apart(p, goal)});
    };
    int iterations = 0;
    const ob::PlannerTerminationCondition bounded([&] { return ptc() || ++iterations > kMarginSearchIterations; });
    geometry::Path2 path = searchOmpl(start, goal, bounded, keeps);
    if (!path.empty()) return path;
  }
  return searchOmpl(start, goal, ptc, nullptr);
}

geometry::Path2 DlmPlanner::searchOmpl(const geometry::Pose2& start, const geometry::Pose2& goal,
                                       const ob::PlannerTerminationCondition& ptc,
                                       const std::function<bool(const geometry::Pose2&)>& keeps) {
  // An inner space, so the prior sampler never leaks into the caller's problem.
  const ob::SpaceInformationPtr outer = si_;
  auto space = std::make_shared<ob::SE2StateSpace>();
  space->setBounds(outer->getStateSpace()->as<ob::SE2StateSpace>()->getBounds());
  if (options_.use_prior_sampler) {
    auto tube = std::make_shared<std::vector<geometry::Path2>>(samples_);
    if (!prior_.empty()) tube->push_back(prior_);
    auto spread = spread_.empty() ? nullptr : std::make_shared<const std::vector<double>>(spread_);
    space->setStateSamplerAllocator(priorSamplerAllocator(tube, options_.sampler, spread));
  }
  auto si = std::make_shared<ob::SpaceInformation>(space);
  if (keeps) {
    const ob::StateValidityCheckerPtr valid = outer->getStateValidityChecker();
    si->setStateValidityChecker([valid, &keeps](const ob::State* s) { return keeps(poseOf(s)) && valid->isValid(s); });
  } else {
    si->setStateValidityChecker(outer->getStateValidityChecker());
  }
  si->setStateValidityCheckingResolution(outer->getStateValidityCheckingResolution());
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(stateOf(space, start), stateOf(space, goal), 1e-6);
  og::RRTConnect rrt(si);
  rrt.setProblemDefinition(pdef);
  rrt.setup();
  if (rrt.solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION) return {};
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  // The headings continue from the start's own (continuous) value.
  return toPath(path->getStates(), start.theta);
}

geometry::Path2 DlmPlanner::project(const geometry::Path2& reference, const geometry::Path2& guess,
                                    const ob::PlannerTerminationCondition& ptc) {
  const constraints::TrajectoryProjection projection(world_->clearance());
  const double radius = world_->robot().boundingRadius();
  const geometry::Path2 dense =
      geometry::unwrapHeadings(geometry::densify(withoutDuplicates(reference), options_.waypoint_step, radius));
  constraints::ProjectionOptions o = options_.projection;
  o.bounds = world_->area();
  // The termination condition is the one stop: the options' own stop fields are not read.
  o.deadline.reset();
  o.cancel = nullptr;
  o.should_stop = [&ptc] { return static_cast<bool>(ptc); };
  // No wall clock of its own: a clock would make the answer depend on the machine's load.
  // Iterations bound each solve; the plan's deadline (ptc) only decides whether it finished.
  o.time_limit_s = std::numeric_limits<double>::infinity();
  const double floor = marginFloor(options_, *world_);
  const double c_start = world_->clearance()->clearance(dense.front());
  const double c_goal = world_->clearance()->clearance(dense.back());
  // The safety margin first; where it cannot be met (infeasible, or the dense check fails),
  // the next smaller level, so the path keeps the largest clearance it can.
  std::vector<double> levels = marginLevels(options_.safety_margin, floor);
  geometry::Path2 seed = guess;
  for (std::size_t k = 0; k < levels.size() && !ptc; ++k) {
    // Clearance is constrained at the poses only; between two of them the body may pass a
    // corner a few millimetres closer, and the dense check (checkMargin) counts those too.
    // The floor itself is what the projection always kept: no allowance there.
    const double level = levels[k] > floor ? levels[k] + kBetweenPoses : levels[k];
    o.margins = requiredClearance(dense, radius, level, floor, c_start, c_goal);
    // A level above the floor that is out of reach would spend Ipopt's whole budget proving
    // it: it gets a bounded number of iterations (a feasible one converges in a few dozen). A
    // solve they end at a feasible iterate has reached the level: that path is kept (usable()),
    // not traded for a smaller margin.
    o.max_iterations = k + 1 < levels.size() ? std::min(kUpperLevelIterations, options_.projection.max_iterations)
                                             : options_.projection.max_iterations;
    auto t0 = Clock::now();
    const constraints::ProjectionResult r = projection.project(dense, seed, o);
    stats_.optimization_ms += msSince(t0);
    stats_.iterations += r.iterations;
    stats_.projection = r.status;
    if (r.path.empty()) break;
    if (r.status == constraints::ProjectionStatus::kCancelled) {
      // The deadline stopped this solve: its last iterate is an answer only if it is verified,
      // and the answer then says the deadline cut it short (stats_.deadline_cut).
      stats_.deadline_cut = true;
      t0 = Clock::now();
      const bool free = world_->pathFree(r.path, options_.verify_step);
      stats_.verification_ms += msSince(t0);
      if (!free) return {};
      stats_.margin_level = floor;
      return r.path;
    }
    t0 = Clock::now();
    const bool free = r.usable() && world_->pathFree(r.path, options_.verify_step);
    stats_.verification_ms += msSince(t0);
    if (free) {
      stats_.margin_level = levels[k];
      return r.path;
    }
    if (r.usable()) seed = r.path;
    // At the floor, a solve whose body still clips a corner between poses gets one wider try.
    if (r.usable() && k + 1 == levels.size() && levels[k] == floor) levels.push_back(1.6 * floor);
  }
  if (ptc) stats_.deadline_cut = true;  // levels were left untried
  return {};
}

ob::PlannerStatus DlmPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  stats_ = {};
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
    // Free by FCL is not enough: the consensus must keep the safety margin too (the distance
    // field first: it is the cheaper check).
    const bool free =
        inside &&
        checkMargin(*world_, prior_, options_.verify_step, options_.safety_margin, marginFloor(options_, *world_))
            .met &&
        world_->pathFree(prior_, options_.verify_step);
    stats_.verification_ms += msSince(t0);
    if (free) {
      stats_.prior_was_free = true;
      answer = prior_;
    }
  }
  if (answer.empty()) {
    auto t0 = Clock::now();
    if (seed_.size() >= 2 && sameGoal(seed_.front(), start) && sameGoal(seed_.back(), goal) &&
        world_->pathFree(seed_, options_.verify_step)) {
      stats_.seeded = true;
      stats_.ompl_path = geometry::unwrapHeadings(seed_);
      stats_.verification_ms += msSince(t0);
    } else {
      stats_.ompl_path = runOmpl(start, goal, ptc);
      stats_.planning_ms = msSince(t0);
    }
    if (stats_.ompl_path.empty()) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
    geometry::Path2 reference = prior_;
    if (reference.empty()) {
      reference = stats_.ompl_path;
    } else {
      reference.front() = start;
      if (!sameGoal(reference.back(), goal)) reference = bendToGoal(reference, goal);
    }
    answer = project(reference, stats_.ompl_path, ptc);
    stats_.projected = !answer.empty();
    // Cut short with nothing projected: the unprojected OMPL path is a different answer than
    // the same query gets with time to finish, so it is not returned (the plan timed out).
    if (answer.empty() && stats_.deadline_cut) return ob::PlannerStatus::TIMEOUT;
    if (answer.empty()) {
      // The OMPL path is valid at the motion checker's resolution; confirm it densely.
      t0 = Clock::now();
      if (world_->pathFree(stats_.ompl_path, options_.verify_step)) answer = stats_.ompl_path;
      stats_.verification_ms += msSince(t0);
    }
  }
  if (answer.empty()) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
  auto path = std::make_shared<og::PathGeometric>(si_);
  ob::State* s = si_->allocState();
  for (const auto& p : answer) {
    toState(p, s);
    path->append(s);
  }
  si_->freeState(s);
  pdef_->addSolutionPath(path, false, 0.0, getName());
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace s2t::planning
