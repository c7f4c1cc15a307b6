#pragma once
// Poses <-> OMPL SE(2) states, in one place, and the SE(2) setup every
// planning user shares.
//
// A state's yaw is wrapped to [-pi, pi]; a geometry::Pose2's heading is
// continuous. toPath() puts headings back on a continuous branch: each state
// takes the branch nearest the previous pose's heading (the first, the branch
// of `first_heading`), so a continuous path sent through states with toState()
// comes back exactly (bit for bit) when consecutive headings differ by less
// than pi and lie within a few turns of zero.

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <memory>
#include <optional>
#include <vector>

#include "geometry/pose.h"
#include "planning/world.h"

namespace s2t::planning {

/// Writes `pose` into an SE(2) state (heading wrapped).
void toState(const geometry::Pose2& pose, ompl::base::State* state);
/// A scoped SE(2) state of `space` at `pose` (heading wrapped).
ompl::base::ScopedState<ompl::base::SE2StateSpace> stateOf(const ompl::base::StateSpacePtr& space,
                                                           const geometry::Pose2& pose);
/// An SE(2) state as a pose (heading as stored, in [-pi, pi]).
geometry::Pose2 poseOf(const ompl::base::State* state);
/// OMPL's SE(2) states as a path with continuous headings (see above); without
/// `first_heading` the first pose keeps its wrapped heading.
geometry::Path2 toPath(const std::vector<ompl::base::State*>& states,
                       std::optional<double> first_heading = std::nullopt);

/// An SE(2) state space bounded by the world's area, and a SpaceInformation on
/// it whose validity checker is World::isFree and whose motion checks are
/// `step` m apart: the setup the planner, the tests and the benchmark share.
ompl::base::SpaceInformationPtr makeSpaceInformation(const std::shared_ptr<const World>& world, double step = 0.02);

}  // namespace s2t::planning
