#include "maps/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/bounded_read.h"
#include "core/limits.h"
#include "maps/map_error.h"

namespace s2t::maps {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "s2t-scenario";
constexpr int kVersion = 1;
namespace limits = core::limits;

/// Reads one JSON object with a path for messages ("obstacles[1].size") and
/// refuses keys it was not asked about, so a typo never goes unnoticed.
class FieldReader {
 public:
  FieldReader(const json& object, std::string where, const std::string& source)
      : object_(object), where_(std::move(where)), source_(source) {
    if (!object_.is_object()) fail(where_, "must be a JSON object");
  }

  bool has(const std::string& key) {
    seen_.insert(key);
    return object_.contains(key);
  }

  const json& get(const std::string& key) {
    if (!has(key)) fail(path(key), "is missing");
    return object_.at(key);
  }

  double number(const std::string& key) { return asNumber(get(key), path(key)); }

  double positive(const std::string& key) {
    const double v = number(key);
    if (!(v > 0.0)) fail(path(key), "must be positive (got " + format(v) + ")");
    return v;
  }

  std::string string(const std::string& key) {
    const json& v = get(key);
    if (!v.is_string()) fail(path(key), "must be a string");
    return v.get<std::string>();
  }

  bool boolean(const std::string& key) {
    const json& v = get(key);
    if (!v.is_boolean()) fail(path(key), "must be true or false");
    return v.get<bool>();
  }

  std::vector<double> numbers(const std::string& key, std::size_t count) {
    const json& v = get(key);
    if (!v.is_array() || v.size() != count)
      fail(path(key), "must be an array of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(asNumber(v[i], path(key) + "[" + std::to_string(i) + "]"));
    return out;
  }

  /// Call last: every key the caller did not read is an error.
  void rejectUnknownKeys() const {
    for (const auto& item : object_.items())
      if (!seen_.count(item.key())) fail(path(item.key()), "is not a known key");
  }

  std::string path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw MapError(source_, "'" + field + "' " + problem);
  }

 private:
  static std::string format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  double asNumber(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "must be finite");
    return d;
  }

  const json& object_;
  std::string where_;
  const std::string& source_;
  std::set<std::string> seen_;
};

// The map does not know what the trials are (guidance/trial_kind.h does); it
// keeps the name, which must at least be a name.
std::string parseTrialName(const std::string& name, FieldReader& r) {
  const bool identifier = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!identifier) r.fail("trial", "is not a trial name (lower-case letters, digits and '_'): '" + name + "'");
  return name;
}

geometry::Area parseArea(const json& j, const std::string& source) {
  FieldReader r(j, "area", source);
  const auto lo = r.numbers("min", 2), hi = r.numbers("max", 2);
  r.rejectUnknownKeys();
  geometry::Area a{{lo[0], lo[1]}, {hi[0], hi[1]}};
  if (!(a.max.x() > a.min.x() && a.max.y() > a.min.y()))
    r.fail("area", "must have max greater than min in x and y (a positive size)");
  return a;
}

Footprint parseRobot(const json& j, const std::string& source) {
  FieldReader r(j, "robot", source);
  const Footprint d;
  const double length = r.has("length") ? r.positive("length") : d.length();
  const double width = r.has("width") ? r.positive("width") : d.width();
  const double height = r.has("height") ? r.positive("height") : d.height();
  for (const auto& [key, v] : {std::pair<const char*, double>{"length", length}, {"width", width}, {"height", height}})
    if (v > limits::kMaxRobotSize)
      r.fail(r.path(key), "must be at most " + std::to_string(limits::kMaxRobotSize) + " m (the limit)");
  const double clearance = r.has("ground_clearance") ? r.number("ground_clearance") : d.groundClearance();
  const double circles = r.has("circles") ? r.positive("circles") : static_cast<double>(d.circles().size());
  r.rejectUnknownKeys();
  if (circles != std::floor(circles) || circles > 64) r.fail("robot.circles", "must be a whole number in [1, 64]");
  if (clearance < 0.0 || clearance >= height) r.fail("robot.ground_clearance", "must lie in [0, height)");
  return Footprint(length, width, height, static_cast<int>(circles), clearance);
}

Obstacle parseObstacle(const json& j, const std::string& where, const std::string& source) {
  FieldReader r(j, where, source);
  Obstacle o;
  const std::string type = r.string("type");
  const auto c = r.numbers("center", 2);
  o.pose = {c[0], c[1], r.has("yaw") ? r.number("yaw") : 0.0};
  o.height = r.positive("height");
  if (o.height > limits::kMaxObstacleHeight)
    r.fail(r.path("height"), "must be at most " + std::to_string(limits::kMaxObstacleHeight) + " m (the limit)");
  o.hidden = r.has("hidden") && r.boolean("hidden");
  if (type == "box") {
    const auto s = r.numbers("size", 2);
    if (!(s[0] > 0.0 && s[1] > 0.0)) r.fail(r.path("size"), "must be positive in both directions");
    o.shape = Obstacle::Shape::kBox;
    o.size = {s[0], s[1]};
  } else if (type == "cylinder") {
    o.shape = Obstacle::Shape::kCylinder;
    o.radius = r.positive("radius");
  } else {
    r.fail(r.path("type"), "must be \"box\" or \"cylinder\" (got \"" + type + "\")");
  }
  r.rejectUnknownKeys();
  return o;
}

json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse errors and numbers out of range
    throw MapError(source, std::string("not valid JSON: ") + e.what());
  }
}

json toArray(const Eigen::Vector2d& v) {
  return json::array({v.x(), v.y()});
}

}  // namespace

Eigen::Vector2d Obstacle::halfExtentXY() const {
  if (shape == Shape::kCylinder) return {radius, radius};
  const double c = std::abs(std::cos(pose.theta)), sn = std::abs(std::sin(pose.theta));
  return {0.5 * (c * size.x() + sn * size.y()), 0.5 * (sn * size.x() + c * size.y())};
}

bool Obstacle::containsXY(const Eigen::Vector2d& p) const {
  return signedDistanceXY(p) <= 0.0;
}

double Obstacle::signedDistanceXY(const Eigen::Vector2d& p) const {
  if (shape == Shape::kCylinder) return std::hypot(p.x() - pose.x, p.y() - pose.y) - radius;
  const geometry::Pose2 local = relative(pose, geometry::Pose2{p.x(), p.y(), 0.0});
  const double qx = std::abs(local.x) - size.x() / 2.0, qy = std::abs(local.y) - size.y() / 2.0;
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside + std::min(std::max(qx, qy), 0.0);
}

double treeVoxels(const Scenario& s) {
  const double r = s.resolution;
  const double column = std::ceil(s.robot.height() / r);
  double voxels = (s.area.size().x() / r + 1) * (s.area.size().y() / r + 1) * column;
  for (const Obstacle& o : s.obstacles) {
    const Eigen::Vector2d half = o.halfExtentXY();
    const Eigen::Vector2d lo = (o.center() - half).cwiseMax(s.area.min), hi = (o.center() + half).cwiseMin(s.area.max);
    if (!(hi.x() >= lo.x() && hi.y() >= lo.y())) continue;
    const double above = std::max(0.0, std::ceil(o.height / r) - column);
    voxels += ((hi.x() - lo.x()) / r + 1) * ((hi.y() - lo.y()) / r + 1) * above;
  }
  return voxels;
}

Scenario parseScenario(const std::string& text, const std::string& source) {
  const json root = parseJsonText(text, source);
  FieldReader r(root, "", source);
  if (r.string("format") != kFormat) r.fail("format", std::string("must be \"") + kFormat + "\"");
  const double version = r.number("version");
  if (version != kVersion)
    r.fail("version", "is " + std::to_string(static_cast<int>(version)) + "; this build reads version " +
                          std::to_string(kVersion));

  Scenario s;
  s.name = r.has("name") ? r.string("name") : "";
  s.description = r.has("description") ? r.string("description") : "";
  s.trial = r.has("trial") ? parseTrialName(r.string("trial"), r) : "free";
  s.area = parseArea(r.get("area"), source);
  if (r.has("resolution")) s.resolution = r.positive("resolution");
  if (s.resolution < limits::kMinResolution || s.resolution > limits::kMaxResolution)
    r.fail("resolution", "must lie in [0.01, 1] m");
  const Eigen::Vector2d cells = s.area.size() / s.resolution;
  if (cells.x() * cells.y() > limits::kMaxCells) r.fail("area", "is too large for the resolution (over 4e7 cells)");
  const double reach = limits::kMaxVoxelsFromOrigin * s.resolution;
  if (s.area.min.cwiseAbs().maxCoeff() > reach || s.area.max.cwiseAbs().maxCoeff() > reach)
    r.fail("area", "reaches farther than " + std::to_string(reach) +
                       " m from the origin, beyond OctoMap's range at this resolution (the limit: " +
                       std::to_string(limits::kMaxVoxelsFromOrigin) + " voxels)");
  if (r.has("robot")) s.robot = parseRobot(r.get("robot"), source);

  const Eigen::Vector2d centre = (s.area.min + s.area.max) / 2.0;
  s.start = {centre.x(), centre.y(), 0.0};
  if (r.has("start")) {
    const auto p = r.numbers("start", 3);
    s.start = {p[0], p[1], geometry::wrapAngle(p[2])};
  }
  if (!s.area.contains({s.start.x, s.start.y})) r.fail("start", "lies outside the area");

  if (r.has("targets")) {
    const json& targets = r.get("targets");
    if (!targets.is_array()) r.fail("targets", "must be an array of [x, y] points");
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const std::string where = "targets[" + std::to_string(i) + "]";
      if (!targets[i].is_array() || targets[i].size() != 2 || !targets[i][0].is_number() || !targets[i][1].is_number())
        r.fail(where, "must be an [x, y] point");
      const Eigen::Vector2d t(targets[i][0].get<double>(), targets[i][1].get<double>());
      if (!t.allFinite()) r.fail(where, "must be finite");
      if (!s.area.contains(t)) r.fail(where, "lies outside the area");
      s.targets.push_back(t);
    }
  }
  if (r.has("obstacles")) {
    const json& obstacles = r.get("obstacles");
    if (!obstacles.is_array()) r.fail("obstacles", "must be an array");
    if (obstacles.size() > limits::kMaxObstacles)
      r.fail("obstacles", "holds " + std::to_string(obstacles.size()) + " obstacles; at most " +
                              std::to_string(limits::kMaxObstacles) + " (the limit)");
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      s.obstacles.push_back(parseObstacle(obstacles[i], "obstacles[" + std::to_string(i) + "]", source));
  }
  r.rejectUnknownKeys();
  if (treeVoxels(s) > limits::kMaxVoxels)
    r.fail("obstacles", "the map would need more than " + std::to_string(limits::kMaxVoxels) +
                            " voxels (area, resolution, heights; the limit)");
  return s;
}

Scenario loadScenario(const std::string& path) {
  std::string text;
  const core::ReadOutcome outcome = core::readBounded(path, limits::kMaxScenarioFileBytes, text);
  if (outcome == core::ReadOutcome::kCannotOpen)
    throw MapError(path, "cannot open the scenario file (missing, unreadable or a directory)");
  if (outcome != core::ReadOutcome::kOk) throw MapError(path, core::describe(outcome, limits::kMaxScenarioFileBytes));
  if (text.empty()) throw MapError(path, "the scenario file is empty");
  Scenario s = parseScenario(text, path);
  if (s.name.empty()) {
    const std::size_t slash = path.find_last_of('/');
    s.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
    s.name = s.name.substr(0, s.name.rfind(".json"));
  }
  return s;
}

std::string toJson(const Scenario& s) {
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["name"] = s.name;
  j["description"] = s.description;
  j["trial"] = s.trial;
  j["area"] = {{"min", toArray(s.area.min)}, {"max", toArray(s.area.max)}};
  j["resolution"] = s.resolution;
  j["robot"] = {{"length", s.robot.length()},
                {"width", s.robot.width()},
                {"height", s.robot.height()},
                {"ground_clearance", s.robot.groundClearance()},
                {"circles", s.robot.circles().size()}};
  j["start"] = json::array({s.start.x, s.start.y, s.start.theta});
  j["targets"] = json::array();
  for (const auto& t : s.targets) j["targets"].push_back(toArray(t));
  j["obstacles"] = json::array();
  for (const Obstacle& o : s.obstacles) {
    json jo = {{"center", json::array({o.pose.x, o.pose.y})}, {"height", o.height}};
    if (o.shape == Obstacle::Shape::kBox) {
      jo["type"] = "box";
      jo["size"] = toArray(o.size);
      jo["yaw"] = o.pose.theta;
    } else {
      jo["type"] = "cylinder";
      jo["radius"] = o.radius;
    }
    if (o.hidden) jo["hidden"] = true;  // absent means known: files without the key keep their meaning
    j["obstacles"].push_back(jo);
  }
  return j.dump(2) + "\n";
}

std::shared_ptr<octomap::OcTree> buildOcTree(const Scenario& s, ObstacleSet which) {
  // Scenarios made in code skip parseScenario: the same limits hold here, or the loops below
  // wrap octomap's 16-bit keys and never end.
  if (!(s.resolution >= limits::kMinResolution && s.resolution <= limits::kMaxResolution))
    throw MapError("<scenario>", "resolution must lie in [0.01, 1] m");
  const double reach = limits::kMaxVoxelsFromOrigin * s.resolution;
  if (!(s.area.min.allFinite() && s.area.max.allFinite()) || s.area.min.cwiseAbs().maxCoeff() > reach ||
      s.area.max.cwiseAbs().maxCoeff() > reach)
    throw MapError("<scenario>", "area: reaches farther than " + std::to_string(reach) +
                                     " m from the origin, beyond OctoMap's range at this resolution");
  if (s.obstacles.size() > limits::kMaxObstacles)
    throw MapError("<scenario>", "obstacles: more than " + std::to_string(limits::kMaxObstacles) + " (the limit)");
  for (const Obstacle& o : s.obstacles)
    if (!(o.height > 0 && o.height <= limits::kMaxObstacleHeight))
      throw MapError("<scenario>", "obstacles: a height outside (0, 100] m (the limit)");
  if (!(treeVoxels(s) <= limits::kMaxVoxels))
    throw MapError("<scenario>", "the map would need more than " + std::to_string(limits::kMaxVoxels) + " voxels");
  // Each obstacle's floor bounding box: most voxel columns are far from most obstacles.
  std::vector<const Obstacle*> used;
  std::vector<Eigen::Vector4d> boxes;  // min x, min y, max x, max y
  for (const Obstacle& o : s.obstacles) {
    if (which != ObstacleSet::kAll && o.hidden) continue;
    const Eigen::Vector2d half = o.halfExtentXY();
    used.push_back(&o);
    boxes.emplace_back(o.pose.x - half.x(), o.pose.y - half.y(), o.pose.x + half.x(), o.pose.y + half.y());
  }
  auto tree = std::make_shared<octomap::OcTree>(s.resolution);
  const double r = s.resolution;
  const double eps = 1e-6;
  const octomap::OcTreeKey lo = tree->coordToKey(s.area.min.x() + eps, s.area.min.y() + eps, eps);
  const octomap::OcTreeKey hi = tree->coordToKey(s.area.max.x() - eps, s.area.max.y() - eps, eps);
  const float occupied = tree->getClampingThresMaxLog(), free = tree->getClampingThresMinLog();
  for (unsigned kx = lo[0]; kx <= hi[0]; ++kx) {
    for (unsigned ky = lo[1]; ky <= hi[1]; ++ky) {
      octomap::OcTreeKey key(kx, ky, lo[2]);
      const octomap::point3d c = tree->keyToCoord(key);
      double column = 0.0;  // tallest obstacle over this voxel column
      for (std::size_t i = 0; i < used.size(); ++i) {
        const Eigen::Vector4d& b = boxes[i];
        if (c.x() < b[0] || c.y() < b[1] || c.x() > b[2] || c.y() > b[3]) continue;
        if (used[i]->containsXY({c.x(), c.y()})) column = std::max(column, used[i]->height);
      }
      const double top = std::max(column, s.robot.height());
      for (unsigned kz = lo[2]; (kz - lo[2] + 0.5) * r < top; ++kz) {
        key[2] = static_cast<octomap::key_type>(kz);
        const bool inside = (kz - lo[2] + 0.5) * r < column;
        tree->setNodeValue(key, inside ? occupied : free, true);
      }
    }
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

}  // namespace s2t::maps
