// dlm-render: draws a scenario or an OctoMap, with any paths, to a PNG.

#include <CLI/CLI.hpp>
#include <iostream>

#include "maps/map_error.h"
#include "maps/occupancy_grid.h"
#include "maps/octomap_io.h"
#include "maps/scenario.h"
#include "render/map_picture.h"
#include "render/path_file.h"

namespace {

using namespace s2t;

render::MapPicture pictureOfMap(const std::string& map_path, const maps::Footprint& robot) {
  const auto tree = maps::loadOcTree(map_path);
  render::MapPicture pic;
  pic.title = map_path;
  pic.robot = robot;
  pic.occupancy = maps::sliceOcTree(*tree, robot.groundClearance(), robot.height());
  pic.area = pic.occupancy->bounds();
  return pic;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Draw the robot's world as a PNG: the occupancy slice over the robot's height band, obstacle\n"
      "outlines, start pose, targets, and SE(2) paths from a JSON file (faint samples, one bold\n"
      "answer with heading arrows), with a metre grid, scale bar, legend and title.\n\n"
      "Path file: {\"title\": \"...\", \"paths\": [{\"label\": \"...\", \"style\": \"faint|normal|bold\",\n"
      "            \"poses\": [[x, y, theta], ...]}, ...]}  (metres, radians)\n\n"
      "Exit codes: 0 written, 1 bad input (the message names the file and the problem), 2 usage."};
  std::string scenario_path, map_path, paths_path, out_path, title;
  double ppm = 80.0;
  auto* scenario_opt = app.add_option("--scenario", scenario_path, "scenario JSON file to draw");
  app.add_option("--map", map_path, "OctoMap .bt or .ot file to draw")->excludes(scenario_opt);
  app.add_option("--paths", paths_path, "JSON file of paths to draw over the map");
  app.add_option("--out", out_path, "PNG file to write")->required();
  app.add_option("--title", title, "title (default: the scenario's name, the path file's title or the map file)");
  app.add_option("--pixels-per-metre", ppm, "scale of the picture")->check(CLI::Range(5.0, 400.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (scenario_path.empty() && map_path.empty() && paths_path.empty()) {
    std::cerr << "dlm-render: give --scenario, --map or --paths (see --help)\n";
    return 2;
  }
  try {
    render::MapPicture pic;
    if (!scenario_path.empty()) pic = render::pictureOf(maps::loadScenario(scenario_path));
    if (!map_path.empty()) pic = pictureOfMap(map_path, maps::Footprint());
    if (!paths_path.empty()) {
      render::PathFile file = render::loadPathFile(paths_path);
      pic.paths = std::move(file.paths);
      if (!file.title.empty()) pic.title = file.title;
      if (scenario_path.empty() && map_path.empty()) pic.area = render::areaAround(pic.paths);
    }
    if (!title.empty()) pic.title = title;
    const Eigen::Vector2i size = render::writePng(pic, out_path, {ppm});
    std::cout << "wrote " << out_path << " (" << size.x() << " x " << size.y() << " px)\n";
  } catch (const maps::MapError& e) {
    std::cerr << "dlm-render: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dlm-render: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
