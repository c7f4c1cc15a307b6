// dlm-map: turns a scenario file into an OctoMap (.bt or .ot) that octovis and
// the planner open, and prints what it holds.

#include <CLI/CLI.hpp>
#include <iostream>

#include "maps/map_error.h"
#include "maps/occupancy_grid.h"
#include "maps/octomap_io.h"
#include "maps/scenario.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Build the OctoMap of a scenario: every voxel of the area from the floor to the robot's height is\n"
      "known, occupied inside obstacles and free elsewhere. Open the result with octovis.\n\n"
      "Exit codes: 0 written, 1 bad input (the message names the file and the problem), 2 usage."};
  std::string scenario_path, out_path;
  app.add_option("--scenario", scenario_path, "scenario JSON file (see scenarios/README.md)")->required();
  app.add_option("--out", out_path, "output map, .bt (binary) or .ot (full)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const s2t::maps::Scenario scenario = s2t::maps::loadScenario(scenario_path);
    const auto tree = s2t::maps::buildOcTree(scenario);
    s2t::maps::saveOcTree(*tree, out_path);
    const auto slice =
        s2t::maps::sliceOcTree(*tree, scenario.robot.groundClearance(), scenario.robot.height(), scenario.area);
    std::cout << "wrote " << out_path << ": " << tree->getNumLeafNodes() << " leaves at " << tree->getResolution()
              << " m, " << slice.count(s2t::maps::Cell::kOccupied) << " occupied floor cells of "
              << slice.width() * slice.height() << "\n";
  } catch (const s2t::maps::MapError& e) {
    std::cerr << "dlm-map: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
