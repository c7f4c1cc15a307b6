#pragma once
// What a plan call is asked: a command, the robot's start, the map, a
// deadline and a seed, and the options of every stage.
//
// Ownership: the map and the model are shared (std::shared_ptr<const ...>),
// never copied; a request names files instead when the caller has not loaded
// them (then the call loads them, and a bad file is a status, not a throw).
// Frames and units: world frame of the map, metres, radians.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "constraints/trajectory_projection.h"
#include "geometry/pose.h"
#include "planning/prior_sampler.h"
#include "planning/world.h"

namespace s2t::dlm::model {
class DirectiveModel;
}

namespace s2t::planning {

/// Options of the stages after the DLM.
struct PlanOptions {
  PriorSamplerOptions sampler;                ///< the tube OMPL draws from (its seed comes from the request)
  constraints::ProjectionOptions projection;  ///< Ipopt (its deadline and cancel come from the request)
  double goal_tolerance = 0.05;               ///< m, how near OMPL must reach the goal
  double max_goal_adjustment = 1.5;           ///< m, farthest a goal inside an obstacle may move
  double waypoint_step = 0.05;                ///< m, most a body point moves between two optimised poses
  double verify_step = 0.02;                  ///< m, the dense FCL check of the final path
  int ddim_steps = 10;                        ///< DLM denoising iterations
};

/// One plan.
struct PlanRequest {
  std::string command;  ///< what the person said, as text
  geometry::Pose2 start;    ///< the robot's pose, world frame
  /// The map. Null: `map_file` is loaded; when that is empty too, free space around the start
  /// (at least 24 m square, larger when a sample reaches farther).
  std::shared_ptr<const World> map;
  std::string map_file;  ///< a .bt/.ot OctoMap or a .json scenario
  /// The DLM. Null: `model_file` is loaded.
  std::shared_ptr<const dlm::model::DirectiveModel> model;
  std::string model_file = "models/dlm.model";
  /// When the answer is due; unset: `timeout_s` after the call starts.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double timeout_s = 2.0;
  std::uint64_t seed = 0;                     ///< same seed, same path
  int samples = 16;                           ///< K, DLM samples
  const std::atomic<bool>* cancel = nullptr;  ///< raise to stop the plan early; not owned
  PlanOptions options;
};

}  // namespace s2t::planning
