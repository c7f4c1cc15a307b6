#pragma once
// The JSON file of paths that dlm-render draws:
//
//   {"title": "optional",
//    "paths": [{"label": "...", "style": "faint" | "normal" | "bold",
//               "annotation": "optional text at the first pose",
//               "poses": [[x, y, theta], ...]},
//              [[x, y, theta], ...],  ...]}
//
// A bare list of poses is a normal path without a label. Metres and radians.

#include <string>
#include <vector>

#include "render/map_picture.h"

namespace s2t::render {

/// The contents of a path file.
struct PathFile {
  std::string title;
  std::vector<StyledPath> paths;
};

/// Reads a path file. Throws maps::MapError naming the file and the problem
/// (missing file, bad JSON, unknown key or style, a pose that is not three
/// finite numbers).
PathFile loadPathFile(const std::string& path);

/// Parses path-file JSON text; `source` names it in errors.
PathFile parsePathFile(const std::string& json_text, const std::string& source);

}  // namespace s2t::render
