#pragma once
// Private to guidance: the state of a session whose robot drives as a robot
// (execution.h's kRobot): the base, its pose estimate, the map it knows and
// the planner configured on it, and the closed loop that drives one plan.

#include <memory>

#include "guidance/session.h"

namespace s2t::guidance {

class GuidedSession::Robot {
 public:
  Robot(std::shared_ptr<const planning::World> world, std::shared_ptr<const octomap::OcTree> map,
        std::shared_ptr<const dlm::model::DirectiveModel> model, const SessionOptions& options,
        const geometry::Pose2& start, std::uint64_t seed);

  /// Drives `plan` (ok) from where the robot is: fills the leg's executed path (true poses),
  /// collision, re-plans, driving time and re-planning time. Seeded by `seed` (re-plans).
  void drive(const planning::PlanResult& plan, Leg& leg, std::uint64_t seed);

  geometry::Pose2 estimate() const { return localization_.current(base_.pose()); }
  const geometry::Pose2& truth() const { return base_.pose(); }
  const planning::World& known() const { return *known_; }
  const planning::Planner& planner() const { return *planner_; }

 private:
  bool sense(const geometry::Pose2& estimate);
  /// Re-plans the rest of `plan`'s directive from `estimate` with its prior re-anchored, and
  /// records it in the leg.
  planning::PlanResult replan(const planning::PlanResult& plan, const std::string& reason,
                              const geometry::Pose2& estimate, std::size_t& prior_progress, Leg& leg,
                              std::uint64_t seed);

  std::shared_ptr<const planning::World> world_;
  std::shared_ptr<const dlm::model::DirectiveModel> model_;
  SessionOptions options_;
  std::shared_ptr<octomap::OcTree> map_;  ///< the robot's own map, when it is not the world's
  std::shared_ptr<const planning::World> known_;
  std::unique_ptr<planning::Planner> planner_;
  UnicycleRobot base_;
  Localization localization_;
};

}  // namespace s2t::guidance
