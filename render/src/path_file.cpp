#include "render/path_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "maps/map_error.h"

namespace s2t::render {

using nlohmann::json;

namespace {

geometry::Path2 parsePoses(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_array()) throw maps::MapError(source, "'" + where + "' must be a list of [x, y, theta] poses");
  geometry::Path2 poses;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& p = j[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      throw maps::MapError(source, "'" + at + "' must be [x, y, theta]");
    const geometry::Pose2 pose{p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    if (!geometry::isFinite(pose)) throw maps::MapError(source, "'" + at + "' must be finite");
    poses.push_back(pose);
  }
  return poses;
}

PathStyle parseStyle(const std::string& s, const std::string& where, const std::string& source) {
  if (s == "faint") return PathStyle::kFaint;
  if (s == "normal") return PathStyle::kNormal;
  if (s == "bold") return PathStyle::kBold;
  throw maps::MapError(source, "'" + where + "' must be \"faint\", \"normal\" or \"bold\" (got \"" + s + "\")");
}

StyledPath parsePath(const json& j, const std::string& where, const std::string& source) {
  StyledPath out;
  if (j.is_array()) {
    out.poses = parsePoses(j, where, source);
    return out;
  }
  if (!j.is_object()) throw maps::MapError(source, "'" + where + "' must be a path object or a list of poses");
  for (const auto& item : j.items()) {
    const std::string key = where + "." + item.key();
    if (item.key() == "poses") {
      out.poses = parsePoses(item.value(), key, source);
    } else if (item.key() == "label" || item.key() == "annotation" || item.key() == "style") {
      if (!item.value().is_string()) throw maps::MapError(source, "'" + key + "' must be a string");
      const std::string v = item.value().get<std::string>();
      if (item.key() == "label")
        out.label = v;
      else if (item.key() == "annotation")
        out.annotation = v;
      else
        out.style = parseStyle(v, key, source);
    } else {
      throw maps::MapError(source, "'" + key + "' is not a known key");
    }
  }
  if (!j.contains("poses")) throw maps::MapError(source, "'" + where + ".poses' is missing");
  return out;
}

}  // namespace

PathFile parsePathFile(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw maps::MapError(source, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains("paths"))
    throw maps::MapError(source, "expected an object with a \"paths\" list");
  PathFile out;
  for (const auto& item : root.items()) {
    if (item.key() == "title") {
      if (!item.value().is_string()) throw maps::MapError(source, "'title' must be a string");
      out.title = item.value().get<std::string>();
    } else if (item.key() != "paths") {
      throw maps::MapError(source, "'" + item.key() + "' is not a known key");
    }
  }
  const json& paths = root.at("paths");
  if (!paths.is_array()) throw maps::MapError(source, "'paths' must be a list");
  for (std::size_t i = 0; i < paths.size(); ++i)
    out.paths.push_back(parsePath(paths[i], "paths[" + std::to_string(i) + "]", source));
  return out;
}

PathFile loadPathFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw maps::MapError(path, "cannot open the path file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return parsePathFile(text.str(), path);
}

}  // namespace s2t::render
