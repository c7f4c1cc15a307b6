#include <constraints/collision_checker.h>
#include <maps/scenario.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto scenario = s2t::maps::loadScenario(argv[1]);
  const s2t::constraints::CollisionChecker checker(s2t::maps::buildOcTree(scenario), scenario.robot);
  const bool start_free = !checker.inCollision(scenario.start);
  std::cout << scenario.name << ": start " << (start_free ? "free" : "in collision") << "\n";
  return start_free ? 0 : 1;
}
