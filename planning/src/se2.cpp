#include "planning/se2.h"

#include <cmath>

namespace s2t::planning {

namespace ob = ompl::base;

void toState(const geometry::Pose2& pose, ob::State* state) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(pose.x, pose.y);
  s->setYaw(geometry::wrapAngle(pose.theta));
}

ob::ScopedState<ob::SE2StateSpace> stateOf(const ob::StateSpacePtr& space, const geometry::Pose2& pose) {
  ob::ScopedState<ob::SE2StateSpace> s(space);
  toState(pose, s.get());
  return s;
}

geometry::Pose2 poseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

namespace {

// `wrapped` (in [-pi, pi]) on the branch nearest `reference`. wrapAngle is an
// exact remainder, so wrapped + n * 2 pi is the original heading exactly for
// small n (n * 2 pi is exact for |n| <= 2).
double onBranch(double wrapped, double reference) {
  const double n = std::nearbyint((reference - wrapped) / (2.0 * M_PI));
  return n == 0.0 ? wrapped : wrapped + n * (2.0 * M_PI);
}

}  // namespace

geometry::Path2 toPath(const std::vector<ob::State*>& states, std::optional<double> first_heading) {
  geometry::Path2 out;
  out.reserve(states.size());
  for (const ob::State* s : states) {
    geometry::Pose2 p = poseOf(s);
    if (!out.empty())
      p.theta = onBranch(p.theta, out.back().theta);
    else if (first_heading && std::isfinite(*first_heading))
      p.theta = onBranch(p.theta, *first_heading);
    out.push_back(p);
  }
  return out;
}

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

}  // namespace s2t::planning
