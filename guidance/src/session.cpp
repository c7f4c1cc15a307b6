#include "guidance/session.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/random.h"
#include "dlm/model/directive_model.h"
#include "guidance/src/robot_execution.h"

namespace s2t::guidance {
namespace {

constexpr std::uint64_t kSeedStream = 0x2545F4914F6CDD1Dull;  // this file's draws (core::mixSeed)

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return core::mixSeed(a, b, kSeedStream);
}

double errorTo(const geometry::Pose2& p, const Eigen::Vector2d& t) {
  return std::hypot(t.x() - p.x, t.y() - p.y);
}

}  // namespace

double SessionResult::meanError() const {
  if (target_errors.empty()) return 0.0;
  return std::accumulate(target_errors.begin(), target_errors.end(), 0.0) / double(target_errors.size());
}

double SessionResult::planningSeconds() const {
  double s = 0;
  for (const Leg& l : legs) s += l.planning_s;
  return s;
}

double SessionResult::drivingSeconds() const {
  double s = 0;
  for (const Leg& l : legs) s += l.driving_s;
  return s;
}

GuidedSession::GuidedSession(std::shared_ptr<const planning::World> world,
                             std::shared_ptr<const dlm::model::DirectiveModel> model, const geometry::Pose2& start,
                             SessionOptions options, std::shared_ptr<const octomap::OcTree> map)
    : world_(std::move(world)),
      model_(std::move(model)),
      options_(std::move(options)),
      planner_(map ? nullptr : world_, model_, options_.plan),
      pose_(start) {
  if (!world_) throw std::invalid_argument("guidance::GuidedSession: null world");
  if (map || options_.execution.mode == Execution::kRobot) {
    // A map of its own needs the robot's loop: only its sensor ever adds to that map.
    if (options_.execution.mode != Execution::kRobot)
      throw std::invalid_argument("guidance::GuidedSession: a map of the robot's own needs Execution::kRobot");
    robot_ = std::make_unique<Robot>(world_, map, model_, options_, start, mix(options_.seed, 0x0b0e));
  }
}

GuidedSession::~GuidedSession() = default;

const planning::World& GuidedSession::knownWorld() const {
  return robot_ ? robot_->known() : *world_;
}

const Leg& GuidedSession::command(const std::string& text, std::size_t target,
                                  std::optional<planning::HeardCommand> heard) {
  Leg leg;
  leg.command = text;
  if (heard) leg.transcript_confidence = heard->confidence;
  leg.target = target;
  if (collided_ || !model_) {
    leg.status = collided_ ? planning::PlanStatus::kNoPath : planning::PlanStatus::kBadModel;
    return record(std::move(leg), {});
  }
  planning::PlanQuery query;
  query.command = text;
  query.start = robot_ ? robot_->estimate() : pose_;
  query.timeout_s = options_.plan_timeout_s;
  query.samples = options_.samples;
  query.seed = mix(options_.seed, legs_.size());
  query.heard = heard;
  const planning::PlanResult r = (robot_ ? robot_->planner() : planner_).plan(query);
  leg.status = r.status;
  leg.standardized = r.standardized;
  leg.ignored_words = r.ignored_words;
  leg.planning_s = r.timings.total_ms / 1000.0;
  leg.safety_margin = options_.plan.safety_margin;
  if (robot_) return recordDriven(std::move(leg), r);
  return record(std::move(leg), r.ok() ? r.path : geometry::Path2{});
}

// The robot's loop: it drives the plan from its estimate, re-planning as it goes.
const Leg& GuidedSession::recordDriven(Leg leg, const planning::PlanResult& plan) {
  leg.start = leg.end = pose_;
  leg.min_clearance = std::numeric_limits<double>::infinity();
  if (collided_) {
    leg.collision = true;
  } else if (plan.ok()) {
    leg.planned = plan.path;
    robot_->drive(plan, leg, mix(options_.seed ^ 0x7f4a7c15ull, legs_.size()));
    leg.min_clearance = clearanceOf(leg.executed);
    pose_ = robot_->truth();
    leg.end = pose_;
    leg.end.theta = geometry::wrapAngle(leg.end.theta);
    collided_ = leg.collision;
  }
  legs_.push_back(std::move(leg));
  return legs_.back();
}

double GuidedSession::clearanceOf(const geometry::Path2& executed) const {
  double least = std::numeric_limits<double>::infinity();
  for (const geometry::Pose2& p : executed) least = std::min(least, world_->clearance()->clearance(p));
  return least;
}

const Leg& GuidedSession::follow(const geometry::Path2& planned, const std::string& label, std::size_t target) {
  Leg leg;
  leg.command = label;
  leg.target = target;
  leg.status = planning::PlanStatus::kOk;
  if (robot_ && !planned.empty()) {
    // Driven as a robot, the path is its own prior: a re-plan re-anchors it.
    planning::PlanResult plan;
    plan.status = planning::PlanStatus::kOk;
    plan.command = label;
    plan.path = plan.prior = planned;
    return recordDriven(std::move(leg), plan);
  }
  return record(std::move(leg), planned);
}

// The one place the robot moves: drive, check, advance.
const Leg& GuidedSession::record(Leg leg, const geometry::Path2& planned) {
  leg.start = leg.end = pose_;
  leg.min_clearance = std::numeric_limits<double>::infinity();
  if (collided_) {  // a robot that hit something is stopped for good
    leg.collision = true;
  } else if (!planned.empty()) {
    leg.planned = planned;
    leg.executed = drive(planned, mix(options_.seed ^ 0x5bd1e995ull, legs_.size()));
    leg.collision = !world_->checker().checkPath(leg.executed, options_.check_step).collision_free;
    leg.min_clearance = clearanceOf(geometry::densify(leg.executed, options_.check_step));
    leg.driving_s = drivingTime(leg.executed);
    leg.end = leg.executed.back();
    leg.end.theta = geometry::wrapAngle(leg.end.theta);
    pose_ = leg.end;
    collided_ = leg.collision;
  }
  legs_.push_back(std::move(leg));
  return legs_.back();
}

SessionResult GuidedSession::result(const std::vector<Eigen::Vector2d>& targets, double success_radius) const {
  SessionResult out;
  out.legs = legs_;
  out.collision = collided_;
  out.final_pose = pose_;
  out.min_clearance = std::numeric_limits<double>::infinity();
  for (const Leg& l : legs_) {
    out.replans += static_cast<int>(l.replans.size());
    out.stops += l.stops;
    out.min_clearance = std::min(out.min_clearance, l.min_clearance);
  }
  for (std::size_t t = 0; t < targets.size(); ++t) {
    // Where the robot stood when the person moved on to the next target, or now.
    const auto next = std::find_if(legs_.begin(), legs_.end(), [&](const Leg& l) { return l.target > t; });
    const geometry::Pose2 at = next == legs_.end() ? pose_ : next->start;
    out.target_errors.push_back(errorTo(at, targets[t]));
    out.reached.push_back(!collided_ && out.target_errors.back() <= success_radius);
  }
  out.success =
      !collided_ && !targets.empty() && std::all_of(out.reached.begin(), out.reached.end(), [](bool b) { return b; });
  return out;
}

// The executed path drifts from the plan by an offset that grows with the
// distance travelled, so the end error scales with the leg as a real gait's does.
geometry::Path2 GuidedSession::drive(const geometry::Path2& planned, std::uint64_t seed) const {
  if (options_.tracking_noise <= 0 || planned.size() < 2) return planned;
  const double length = geometry::pathLength(planned);
  if (length <= 0) return planned;
  core::SplitMix64 r(seed);
  const double sigma = options_.tracking_noise * length;
  const double ex = sigma * r.normal(), ey = sigma * r.normal(), et = sigma * r.normal();
  geometry::Path2 out = planned;
  double s = 0;
  for (std::size_t i = 1; i < out.size(); ++i) {
    s += geometry::distance(planned[i - 1], planned[i]);
    const double f = s / length;
    out[i].x += f * ex;
    out[i].y += f * ey;
    out[i].theta += f * et;
  }
  return out;
}

double GuidedSession::drivingTime(const geometry::Path2& path) const {
  double t = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    t += std::max(geometry::distance(path[i - 1], path[i]) / options_.speed,
                  std::abs(path[i].theta - path[i - 1].theta) / options_.turn_rate);
  return t;
}

SessionResult runGuidedSession(std::shared_ptr<const planning::World> world,
                               std::shared_ptr<const dlm::model::DirectiveModel> model, const geometry::Pose2& start,
                               const std::vector<Eigen::Vector2d>& targets, const LeaderOptions& leader,
                               const SessionOptions& options, std::shared_ptr<const octomap::OcTree> map) {
  GuidedSession session(std::move(world), std::move(model), start, options, std::move(map));
  for (std::size_t t = 0; t < targets.size() && !session.collided(); ++t) {
    LeaderOptions lo = leader;
    lo.seed = mix(leader.seed, t);
    const SimulatedLeader person(lo);
    for (int said = 0; !session.collided(); ++said) {
      const std::optional<Utterance> u = person.next(session.pose(), targets[t], said);
      if (!u) break;
      session.command(u->text, t);
    }
  }
  return session.result(targets, leader.success_radius);
}

}  // namespace s2t::guidance
