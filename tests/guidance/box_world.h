#pragma once
// The guidance tests' world: an 8 m x 8 m floor with one 0.6 m x 1.2 m box at (4, 4) (its face
// towards the start is x = 3.7), the start at (1.5, 4) facing it, the target beyond it at (6.5, 4).

#include <memory>

#include "maps/scenario.h"
#include "planning/world.h"

namespace s2t::guidance::test {

inline std::shared_ptr<const planning::World> boxWorld() {
  maps::Scenario s;
  s.name = "box";
  s.start = {1.5, 4.0, 0.0};
  s.targets = {{6.5, 4.0}};
  maps::Obstacle o;
  o.pose = {4.0, 4.0, 0.0};
  o.size = {0.6, 1.2};
  o.height = 0.8;
  s.obstacles = {o};
  return planning::World::fromScenario(s);
}

}  // namespace s2t::guidance::test
