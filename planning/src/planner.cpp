#include "planning/planner.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/limits.h"
#include "core/utf8.h"
#include "dlm/model/directive_model.h"
#include "planning/dlm_planner.h"
#include "planning/reachability.h"
#include "planning/safety_margin.h"
#include "planning/se2.h"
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

// The query's stop, its deadline set: `timeout_s` after `started` when it had none.
StopCondition stopOf(const PlanQuery& query, Clock::time_point started) {
  if (query.stop.deadline()) return query.stop;
  // A timeout outside (0, kMaxTimeout] is answered as a bad request (badQuery); here it only
  // has to convert: inf or NaN cast to an integer is undefined (UBSan found it).
  const double timeout =
      std::isfinite(query.timeout_s) ? std::clamp(query.timeout_s, 0.0, core::limits::kMaxTimeout) : 0.0;
  return query.stop.withDeadline(started + std::chrono::microseconds(static_cast<long long>(timeout * 1e6)));
}

// Robot frame (origin implicit) -> world frame at the start, start first.
geometry::Path2 toWorld(const geometry::Pose2& start, const geometry::Path2& local) {
  geometry::Path2 out{start};
  const geometry::Path2 w = geometry::compose(start, local);
  out.insert(out.end(), w.begin(), w.end());
  return geometry::unwrapHeadings(out);  // compose wraps; the contract is continuous headings
}

std::string metres(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The query's own fields, before any work: the limits of core/limits.h, each named.
std::optional<std::string> badQuery(const PlanQuery& q, bool free_space) {
  if (!geometry::isFinite(q.start)) return "start: the start pose is not finite";
  if (!(std::isfinite(q.timeout_s) && q.timeout_s > 0 && q.timeout_s <= core::limits::kMaxTimeout))
    return "timeout_s: " + metres(q.timeout_s) + " s is not a time in (0, " + metres(core::limits::kMaxTimeout) + "] s";
  const double far = std::max(std::abs(q.start.x), std::abs(q.start.y));
  if (free_space && far > core::limits::kMaxFreeSpaceCoordinate)
    return "start: (" + metres(q.start.x) + ", " + metres(q.start.y) + ") lies farther than " +
           metres(core::limits::kMaxFreeSpaceCoordinate) + " m from the origin; with no map that is the limit";
  return std::nullopt;
}

// No map configured: free space around the start, large enough for every sample.
std::shared_ptr<const World> freeSpaceFor(const geometry::Pose2& start, const std::vector<geometry::Path2>& reach) {
  double half = 12.0;
  for (const auto& path : reach)
    for (const auto& p : path)
      if (geometry::isFinite(p)) half = std::max({half, std::abs(p.x - start.x) + 2.0, std::abs(p.y - start.y) + 2.0});
  return World::freeSpace(start, 2.0 * std::min(half, 100.0));
}

}  // namespace

std::optional<geometry::Pose2> nearestFreePose(const World& world, const geometry::Pose2& goal,
                                               const geometry::Pose2& towards, double margin, double max_distance) {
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

Planner::Planner(std::shared_ptr<const World> world, std::shared_ptr<const dlm::model::DirectiveModel> model,
                 PlannerOptions options)
    : world_(std::move(world)), model_(std::move(model)), options_(std::move(options)) {}

PlanResult Planner::planWithPrior(const PlanQuery& query, const RobotFramePrior& prior) const {
  return planWithPrior(query, prior, stopOf(query, Clock::now()));
}

PlanResult Planner::planWithPrior(const PlanQuery& query, const RobotFramePrior& prior,
                                  const StopCondition& stop) const {
  const auto started = Clock::now();
  PlanResult r;
  r.command = core::toValidUtf8(query.command);
  r.standardized = prior.standardized;
  r.ignored_words = prior.ignored_words;
  r.mapped_words = prior.mapped_words;
  for (const PlanPart& part : prior.parts)
    r.parts.push_back({part.standardized, geometry::compose(query.start, part.goal)});
  r.start = query.start;
  r.safety_margin = options_.safety_margin;
  if (auto bad = badQuery(query, !world_)) return failure(r, PlanStatus::kBadRequest, *bad);
  if (!(std::isfinite(options_.safety_margin) && options_.safety_margin >= 0))
    return failure(r, PlanStatus::kBadRequest, "the safety margin must be a finite distance of at least 0 m");

  r.prior = toWorld(query.start, prior.consensus);
  for (const auto& s : prior.samples) r.samples.push_back(toWorld(query.start, s));
  r.command_goal = r.goal = r.prior.back();
  for (const auto& p : r.prior)
    if (!geometry::isFinite(p)) return failure(r, PlanStatus::kBadModel, "the model produced a non-finite pose");

  std::shared_ptr<const World> world = world_;
  if (!world) {
    std::vector<geometry::Path2> reach = r.samples;
    reach.push_back(r.prior);
    try {
      world = freeSpaceFor(query.start, reach);
    } catch (const std::exception& e) {
      return failure(r, PlanStatus::kBadMap, std::string("map: ") + e.what());
    }
  }
  if (!world->area().contains({query.start.x, query.start.y}))
    return failure(r, PlanStatus::kBadRequest, "start: the start lies outside the map's area");

  if (world->checker().inCollision(query.start))
    return failure(r, PlanStatus::kStartInCollision, "the robot's body at the start overlaps an obstacle");
  if (!world->bodyInside(query.start))
    return failure(r, PlanStatus::kStartInCollision,
                   "the robot's body at the start crosses the area's edge (the edge is a wall)");

  const double floor = marginFloor(options_, *world);
  const bool goal_free = world->isFree(r.goal);
  if (!goal_free || world->clearance()->clearance(r.goal) < options_.goal_clearance) {
    // Where the body keeps the safety margin if such a pose is near enough, else the floor (a
    // free goal: goal_clearance, else it stays).
    const double least = std::max(floor, goal_free ? options_.goal_clearance : 0.0);
    auto moved = nearestFreePose(*world, r.goal, query.start, std::max(options_.safety_margin, least),
                                 options_.max_goal_adjustment);
    if (!moved) moved = nearestFreePose(*world, r.goal, query.start, least, options_.max_goal_adjustment);
    if (!moved && goal_free) moved = r.goal;
    const std::string within = " and no free pose lies within " + metres(options_.max_goal_adjustment) + " m of it";
    if (!moved && !world->area().contains({r.goal.x, r.goal.y}))
      return failure(
          r, PlanStatus::kNoPath,
          "the goal (" + metres(r.goal.x) + ", " + metres(r.goal.y) + ") lies outside the map's area" + within);
    if (!moved && !world->bodyInside(r.goal))
      return failure(r, PlanStatus::kNoPath, "the robot's body at the goal crosses the area's edge" + within);
    if (!moved) return failure(r, PlanStatus::kNoPath, "the goal is inside an obstacle" + within);
    r.goal_adjusted = !(*moved == r.goal);
    r.goal = *moved;
  }
  if (r.prior.size() > 1 && provablyUnreachable(*world, query.start, r.goal))
    return failure(r, PlanStatus::kNoPath,
                   "no path: the free space around the start does not reach the goal (it is enclosed)");

  bool deadline_cut = false;
  if (r.prior.size() == 1) {  // "stop": the empty motion
    r.path = r.prior;
    r.prior_was_free = true;
  } else {
    const ob::SpaceInformationPtr si = makeSpaceInformation(world, options_.verify_step);
    og::SimpleSetup setup(si);
    setup.setStartAndGoalStates(stateOf(si->getStateSpace(), query.start), stateOf(si->getStateSpace(), r.goal),
                                options_.goal_tolerance);
    PlannerOptions o = options_;
    o.sampler.seed = query.seed * 7919 + 17;
    auto planner = std::make_shared<DlmPlanner>(si, world, o);
    // The world-frame prior starts with the start itself, where the samples do not spread.
    std::vector<double> spread;
    if (!prior.spread.empty()) {
      spread.push_back(0.0);
      spread.insert(spread.end(), prior.spread.begin(), prior.spread.end());
    }
    planner->setPrior(r.prior, r.samples, std::move(spread));
    if (!prior.seed.empty()) planner->setSeed(toWorld(query.start, prior.seed));
    setup.setPlanner(planner);
    const ob::PlannerStatus status = setup.solve(stop.toOmpl());
    const DlmPlannerStats& stats = planner->stats();
    r.timings.planning_ms = stats.planning_ms;
    r.timings.optimization_ms = stats.optimization_ms;
    r.timings.verification_ms = stats.verification_ms;
    r.prior_was_free = stats.prior_was_free;
    r.seeded = stats.seeded;
    r.projected = stats.projected;
    r.projection = stats.projection;
    r.optimizer_iterations = stats.iterations;
    deadline_cut = stats.deadline_cut;
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      r.timings.total_ms = msSince(started);
      if (stop.cancelled()) return failure(r, PlanStatus::kCancelled, "cancelled");
      if (stop.timedOut() && stats.deadline_cut && !stats.ompl_path.empty())
        return failure(r, PlanStatus::kTimedOut,
                       "the deadline passed before the path was projected (OMPL's unprojected path is not returned)");
      if (stop.timedOut()) return failure(r, PlanStatus::kTimedOut, "the deadline passed before a path was found");
      return failure(r, PlanStatus::kNoPath, "no collision-free path to the goal");
    }
    // The answer is the problem's solution path; its headings continue from the start's.
    r.path = toPath(setup.getSolutionPath().getStates(), query.start.theta);
  }
  const MarginCheck kept = checkMargin(*world, r.path, options_.verify_step, options_.safety_margin, floor);
  r.min_clearance = kept.min_clearance;
  r.margin_met = kept.met;
  r.status = r.goal_adjusted ? PlanStatus::kGoalAdjusted : PlanStatus::kOk;
  if (deadline_cut) {
    r.status = PlanStatus::kDeadlineCut;
    r.error =
        "the deadline stopped the projection before it converged: the path is verified collision-free but "
        "is not the answer this query gets with time to finish";
  }
  r.timings.total_ms = msSince(started);
  return r;
}

PlanResult Planner::plan(const PlanQuery& query) const {
  const auto started = Clock::now();
  PlanResult r;
  // Bytes that are not UTF-8 become U+FFFD, so the command can be written as JSON and shown.
  r.command = core::toValidUtf8(query.command);
  if (const std::size_t bad = core::invalidUtf8Bytes(query.command))
    r.warnings.push_back("command: " + std::to_string(bad) +
                         " byte(s) that are not UTF-8 were replaced by U+FFFD (and not read)");
  r.start = query.start;
  r.safety_margin = options_.safety_margin;
  if (query.command.size() > core::limits::kMaxCommandBytes)
    return failure(r, PlanStatus::kBadRequest,
                   "command: " + std::to_string(query.command.size()) + " bytes; at most " +
                       std::to_string(core::limits::kMaxCommandBytes) + " (the limit)");
  if (query.heard) {
    r.transcript = r.command;
    r.transcript_confidence = query.heard->confidence;
    if (query.command.find_first_not_of(" \t\r\n") == std::string::npos)
      return failure(r, PlanStatus::kNoSpeech, "no speech was heard");
    if (!(query.heard->confidence >= options_.min_transcript_confidence))
      return failure(r, PlanStatus::kAskToRepeat,
                     "please say it again: the transcript \"" + r.command + "\" is too unsure (confidence " +
                         std::to_string(query.heard->confidence) + ")");
  }
  if (query.samples < 1) return failure(r, PlanStatus::kBadRequest, "samples: the sample count must be positive");
  if (auto bad = badQuery(query, !world_)) return failure(r, PlanStatus::kBadRequest, *bad);
  if (!model_) return failure(r, PlanStatus::kBadModel, "no model: the planner was configured without one");
  dlm::model::SampleOptions so;
  so.samples = query.samples;
  so.seed = query.seed;
  so.ddim_steps = options_.ddim_steps;
  so.threads = options_.sample_threads;
  const auto t0 = Clock::now();
  dlm::model::MotionSamples m;
  try {
    m = model_->sample(query.command, so);
  } catch (const std::invalid_argument& e) {
    // The model refuses options outside its limits (the sample count, the denoising steps): the query's fault.
    return failure(r, PlanStatus::kBadRequest, std::string("the request is out of the model's range: ") + e.what());
  } catch (const std::exception& e) {
    return failure(r, PlanStatus::kBadModel, std::string("the model failed: ") + e.what());
  }
  const double dlm_ms = msSince(t0);
  r.standardized = m.standardized;
  r.ignored_words = m.ignored_words;
  r.mapped_words = m.mapped_words;
  r.warnings.insert(r.warnings.end(), m.warnings.begin(), m.warnings.end());
  if (!m.ok()) {
    r.timings.dlm_ms = dlm_ms;
    r.timings.total_ms = msSince(started);
    if (m.status == dlm::model::MotionSamples::Status::kOutOfRange)
      return failure(r, PlanStatus::kBadRequest, m.message);
    if (m.status == dlm::model::MotionSamples::Status::kUnplacedGoal)
      return failure(r, PlanStatus::kAskWhere, m.message);
    return failure(r, PlanStatus::kNotAMotion, m.message.empty() ? "the command has no motion meaning" : m.message);
  }
  std::vector<PlanPart> parts;
  for (const dlm::model::MotionPart& p : m.parts) parts.push_back({p.standardized, p.final_pose});
  const std::vector<std::string> warnings = r.warnings;
  const std::string command = r.command;
  RobotFramePrior prior;
  prior.samples = std::move(m.samples);
  prior.consensus = std::move(m.consensus);
  prior.spread = std::move(m.spread);
  prior.standardized = m.standardized;
  prior.ignored_words = m.ignored_words;
  prior.mapped_words = m.mapped_words;
  prior.parts = std::move(parts);
  r = planWithPrior(query, prior, stopOf(query, started));
  r.command = command;
  r.warnings = warnings;
  if (query.heard) r.transcript = command, r.transcript_confidence = query.heard->confidence;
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
    case PlanStatus::kBadAudio:
      return "bad audio";
    case PlanStatus::kNoSpeech:
      return "no speech";
    case PlanStatus::kAskToRepeat:
      return "ask to repeat";
    case PlanStatus::kAskWhere:
      return "ask where";
    case PlanStatus::kDeadlineCut:
      return "deadline cut";
  }
  return "unknown";
}

}  // namespace s2t::planning
