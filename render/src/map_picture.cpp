#include "render/map_picture.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace s2t::render {

namespace {

constexpr double kLeft = 56, kTop = 48, kBottom = 58, kLegendWidth = 230, kRight = 16;

const Color kOccupied{0.30, 0.30, 0.30}, kUnknown{0.90, 0.90, 0.90}, kObstacle{0.90, 0.49, 0.13},
    kStart{0.16, 0.60, 0.25}, kTarget{0.85, 0.15, 0.15}, kFaint{0.25, 0.45, 0.75}, kBold{0.10, 0.18, 0.50};
const double kHiddenDash[] = {6.0, 4.0};  // px
const Color kPalette[] = {{0.80, 0.30, 0.55}, {0.15, 0.55, 0.55}, {0.55, 0.35, 0.15}, {0.45, 0.25, 0.70}};

/// World-to-image mapping and the Cairo context, for the drawing helpers.
class Canvas {
 public:
  Canvas(cairo_t* cr, const geometry::Area& area, double scale) : cr_(cr), area_(area), scale_(scale) {}

  Eigen::Vector2d px(double x, double y) const {
    return {kLeft + (x - area_.min.x()) * scale_, kTop + (area_.max.y() - y) * scale_};
  }
  double scale() const { return scale_; }
  cairo_t* cr() const { return cr_; }
  const geometry::Area& area() const { return area_; }

  void color(const Color& c, double alpha = 1.0) const { cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha); }
  void moveTo(double x, double y) const {
    auto p = px(x, y);
    cairo_move_to(cr_, p.x(), p.y());
  }
  void lineTo(double x, double y) const {
    auto p = px(x, y);
    cairo_line_to(cr_, p.x(), p.y());
  }

  void polygon(const std::vector<Eigen::Vector2d>& corners) const {
    moveTo(corners[0].x(), corners[0].y());
    for (std::size_t i = 1; i < corners.size(); ++i) lineTo(corners[i].x(), corners[i].y());
    cairo_close_path(cr_);
  }

  void text(double x_px, double y_px, const std::string& s, double size, bool bold = false) const {
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_move_to(cr_, x_px, y_px);
    cairo_show_text(cr_, s.c_str());
  }

  double textWidth(const std::string& s, double size) const {
    cairo_set_font_size(cr_, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  }

 private:
  cairo_t* cr_;
  geometry::Area area_;
  double scale_;
};

void drawOccupancy(const Canvas& c, const maps::OccupancyGrid& grid) {
  const double r = grid.resolution();
  for (int iy = 0; iy < grid.height(); ++iy)
    for (int ix = 0; ix < grid.width(); ++ix) {
      const maps::Cell cell = grid.at(ix, iy);
      if (cell == maps::Cell::kFree) continue;
      const Eigen::Vector2d lo = grid.origin() + Eigen::Vector2d(ix, iy + 1) * r;
      const Eigen::Vector2d p = c.px(lo.x(), lo.y());
      c.color(cell == maps::Cell::kOccupied ? kOccupied : kUnknown);
      // A hair wider than the cell so that neighbours leave no seam.
      cairo_rectangle(c.cr(), p.x(), p.y(), r * c.scale() + 0.5, r * c.scale() + 0.5);
      cairo_fill(c.cr());
    }
}

void drawGridLines(const Canvas& c) {
  const geometry::Area& a = c.area();
  cairo_set_line_width(c.cr(), 1.0);
  c.color({0.85, 0.85, 0.85});
  for (double x = std::ceil(a.min.x()); x <= a.max.x(); x += 1.0) c.moveTo(x, a.min.y()), c.lineTo(x, a.max.y());
  for (double y = std::ceil(a.min.y()); y <= a.max.y(); y += 1.0) c.moveTo(a.min.x(), y), c.lineTo(a.max.x(), y);
  cairo_stroke(c.cr());
}

void drawFrameAndTicks(const Canvas& c) {
  const geometry::Area& a = c.area();
  cairo_set_line_width(c.cr(), 1.0);
  c.color({0.2, 0.2, 0.2});
  c.polygon({{a.min.x(), a.min.y()}, {a.max.x(), a.min.y()}, {a.max.x(), a.max.y()}, {a.min.x(), a.max.y()}});
  cairo_stroke(c.cr());
  c.color({0.3, 0.3, 0.3});
  const int step = std::max(1, static_cast<int>(std::ceil(40.0 / c.scale())));  // a label every >= 40 px
  for (double x = std::ceil(a.min.x()); x <= a.max.x(); x += step) {
    const auto p = c.px(x, a.min.y());
    const std::string s = std::to_string(static_cast<int>(x));
    c.text(p.x() - c.textWidth(s, 11) / 2, p.y() + 15, s, 11);
  }
  for (double y = std::ceil(a.min.y()); y <= a.max.y(); y += step) {
    const auto p = c.px(a.min.x(), y);
    const std::string s = std::to_string(static_cast<int>(y));
    c.text(p.x() - 8 - c.textWidth(s, 11), p.y() + 4, s, 11);
  }
  const auto corner = c.px(a.max.x(), a.min.y());
  c.text(corner.x() - c.textWidth("x (m)", 11), corner.y() + 30, "x (m)", 11);
  const auto top = c.px(a.min.x(), a.max.y());
  c.text(top.x() - 44, top.y() - 8, "y (m)", 11);
}

void drawObstacle(const Canvas& c, const maps::Obstacle& o) {
  cairo_set_line_width(c.cr(), 2.0);
  if (o.shape == maps::Obstacle::Shape::kCylinder) {
    const auto p = c.px(o.pose.x, o.pose.y);
    cairo_new_sub_path(c.cr());
    cairo_arc(c.cr(), p.x(), p.y(), o.radius * c.scale(), 0, 2 * M_PI);
  } else {
    c.polygon(maps::Footprint(o.size.x(), o.size.y()).cornersAt(o.pose));
  }
  if (o.hidden) {  // not in the map the robot starts with: a light fill, a dashed outline
    c.color(kObstacle, 0.18);
    cairo_fill_preserve(c.cr());
    cairo_set_dash(c.cr(), kHiddenDash, 2, 0);
  }
  c.color(kObstacle);
  cairo_stroke(c.cr());
  cairo_set_dash(c.cr(), nullptr, 0, 0);
}

void drawBody(const Canvas& c, const maps::Footprint& robot, const geometry::Pose2& pose, const Color& color,
              double fill_alpha) {
  c.polygon(robot.cornersAt(pose));
  c.color(color, fill_alpha);
  cairo_fill_preserve(c.cr());
  c.color(color);
  cairo_set_line_width(c.cr(), 1.5);
  cairo_stroke(c.cr());
}

/// A filled triangle at `pose` pointing along its heading, `size` metres long.
void drawArrow(const Canvas& c, const geometry::Pose2& pose, double size) {
  const auto tip = geometry::compose(pose, geometry::Pose2{size * 0.6, 0, 0});
  const auto left = geometry::compose(pose, geometry::Pose2{-size * 0.4, size * 0.35, 0});
  const auto right = geometry::compose(pose, geometry::Pose2{-size * 0.4, -size * 0.35, 0});
  c.polygon({{tip.x, tip.y}, {left.x, left.y}, {right.x, right.y}});
  cairo_fill(c.cr());
}

Color colorOf(const StyledPath& p, int& palette_index) {
  if (p.color) return *p.color;
  if (p.style == PathStyle::kFaint) return kFaint;
  if (p.style == PathStyle::kBold) return kBold;
  return kPalette[palette_index++ % 4];
}

void strokePath(const Canvas& c, const geometry::Path2& poses, double width, const Color& color, double alpha) {
  if (poses.empty()) return;
  cairo_set_line_width(c.cr(), width);
  cairo_set_line_join(c.cr(), CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(c.cr(), CAIRO_LINE_CAP_ROUND);
  c.color(color, alpha);
  c.moveTo(poses[0].x, poses[0].y);
  for (const auto& p : poses) c.lineTo(p.x, p.y);
  cairo_stroke(c.cr());
}

/// Heading arrows every ~0.5 m of travel and wherever the heading turned
/// by 30 degrees since the last arrow, so turns in place show too.
void drawHeadings(const Canvas& c, const geometry::Path2& poses, const Color& color) {
  c.color(color);
  double travelled = 0.5;
  const geometry::Pose2* last = nullptr;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i > 0) travelled += geometry::distance(poses[i - 1], poses[i]);
    const bool turned = last && geometry::angularDistance(*last, poses[i]) > M_PI / 6;
    if (travelled >= 0.5 || turned || i + 1 == poses.size()) {
      drawArrow(c, poses[i], 0.22);
      travelled = 0.0;
      last = &poses[i];
    }
  }
}

struct LegendEntry {
  std::string label;
  Color color;
  enum Kind { kLine, kFaintLine, kBox, kDot, kOutline, kDashedOutline } kind;
};

void drawLegend(const Canvas& c, const std::vector<LegendEntry>& entries, double x0, double y0) {
  double y = y0;
  for (const LegendEntry& e : entries) {
    cairo_t* cr = c.cr();
    c.color(e.color, e.kind == LegendEntry::kFaintLine ? 0.5 : 1.0);
    switch (e.kind) {
      case LegendEntry::kLine:
      case LegendEntry::kFaintLine:
        cairo_set_line_width(cr, e.kind == LegendEntry::kLine ? 3.0 : 1.5);
        cairo_move_to(cr, x0, y - 4);
        cairo_line_to(cr, x0 + 24, y - 4);
        cairo_stroke(cr);
        break;
      case LegendEntry::kBox:
        cairo_rectangle(cr, x0 + 4, y - 10, 16, 12);
        cairo_fill(cr);
        break;
      case LegendEntry::kOutline:
        cairo_set_line_width(cr, 2.0);
        cairo_rectangle(cr, x0 + 4, y - 10, 16, 12);
        cairo_stroke(cr);
        break;
      case LegendEntry::kDashedOutline:
        cairo_rectangle(cr, x0 + 4, y - 10, 16, 12);
        c.color(e.color, 0.18);
        cairo_fill_preserve(cr);
        c.color(e.color);
        cairo_set_line_width(cr, 2.0);
        cairo_set_dash(cr, kHiddenDash, 2, 0);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        break;
      case LegendEntry::kDot:
        cairo_arc(cr, x0 + 12, y - 4, 6, 0, 2 * M_PI);
        cairo_fill(cr);
        break;
    }
    c.color({0.1, 0.1, 0.1});
    std::string label = e.label.size() > 30 ? e.label.substr(0, 29) + "..." : e.label;
    c.text(x0 + 32, y, label, 12);
    y += 20;
  }
}

void drawScaleBar(const Canvas& c, double y_px) {
  const auto p0 = c.px(c.area().min.x(), c.area().min.y());
  const double len = c.scale();  // one metre
  cairo_set_line_width(c.cr(), 3.0);
  c.color({0.1, 0.1, 0.1});
  cairo_move_to(c.cr(), p0.x(), y_px);
  cairo_line_to(c.cr(), p0.x() + len, y_px);
  cairo_stroke(c.cr());
  cairo_set_line_width(c.cr(), 1.5);
  for (double x : {p0.x(), p0.x() + len}) {
    cairo_move_to(c.cr(), x, y_px - 5);
    cairo_line_to(c.cr(), x, y_px + 5);
  }
  cairo_stroke(c.cr());
  c.text(p0.x() + len + 8, y_px + 4, "1 m", 12);
}

std::vector<LegendEntry> drawPaths(const Canvas& c, const MapPicture& pic) {
  std::vector<LegendEntry> legend;
  std::map<std::string, bool> faint_labels;
  int palette = 0;
  // Faint first, bold last, so the answer sits on top of its samples.
  for (PathStyle style : {PathStyle::kFaint, PathStyle::kNormal, PathStyle::kBold})
    for (const StyledPath& p : pic.paths) {
      if (p.style != style) continue;
      const Color color = colorOf(p, palette);
      if (style == PathStyle::kFaint) {
        strokePath(c, p.poses, 1.2, color, 0.3);
        if (!p.label.empty() && !faint_labels[p.label]) {
          faint_labels[p.label] = true;
          legend.push_back({p.label, color, LegendEntry::kFaintLine});
        }
        continue;
      }
      const bool bold = style == PathStyle::kBold;
      strokePath(c, p.poses, bold ? 3.5 : 2.0, color, 1.0);
      if (bold && !p.poses.empty()) {
        drawHeadings(c, p.poses, color);
        drawBody(c, pic.robot, p.poses.back(), color, 0.15);
      }
      if (!p.label.empty()) legend.push_back({p.label, color, LegendEntry::kLine});
    }
  return legend;
}

void drawAnnotations(const Canvas& c, const MapPicture& pic) {
  for (const StyledPath& p : pic.paths) {
    if (p.annotation.empty() || p.poses.empty()) continue;
    const auto at = c.px(p.poses.front().x, p.poses.front().y);
    const std::string s = p.annotation.size() > 48 ? p.annotation.substr(0, 47) + "..." : p.annotation;
    const double w = c.textWidth(s, 11);
    c.color({1, 1, 1}, 0.8);
    cairo_rectangle(c.cr(), at.x() + 8, at.y() - 22, w + 6, 15);
    cairo_fill(c.cr());
    c.color({0.1, 0.1, 0.1});
    c.text(at.x() + 11, at.y() - 10, s, 11);
  }
}

}  // namespace

MapPicture pictureOf(const maps::Scenario& scenario) {
  MapPicture pic;
  pic.title = scenario.name;
  pic.area = scenario.area;
  pic.occupancy = maps::sliceOcTree(*maps::buildOcTree(scenario, maps::ObstacleSet::kKnownAtStart),
                                    scenario.robot.groundClearance(), scenario.robot.height(), scenario.area);
  pic.obstacles = scenario.obstacles;
  pic.robot = scenario.robot;
  pic.start = scenario.start;
  pic.targets = scenario.targets;
  return pic;
}

geometry::Area areaAround(const std::vector<StyledPath>& paths, double margin) {
  Eigen::Vector2d lo(0, 0), hi(0, 0);
  for (const StyledPath& p : paths)
    for (const geometry::Pose2& q : p.poses) {
      lo = lo.cwiseMin(Eigen::Vector2d(q.x, q.y));
      hi = hi.cwiseMax(Eigen::Vector2d(q.x, q.y));
    }
  return {(lo.array() - margin).floor().matrix(), (hi.array() + margin).ceil().matrix()};
}

Eigen::Vector2i writePng(const MapPicture& pic, const std::string& path, const PngOptions& options) {
  const Eigen::Vector2d size = pic.area.size();
  if (!(size.x() > 0 && size.y() > 0)) throw std::runtime_error(path + ": the picture's area is empty");
  const double scale = std::min(options.pixels_per_metre, options.max_side_px / std::max(size.x(), size.y()));
  const int width = static_cast<int>(kLeft + size.x() * scale + kRight + kLegendWidth);
  const int height = static_cast<int>(kTop + std::max(size.y() * scale, 260.0) + kBottom);

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  const Canvas c(cr, pic.area, scale);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  drawGridLines(c);
  if (pic.occupancy) drawOccupancy(c, *pic.occupancy);
  drawFrameAndTicks(c);
  for (const maps::Obstacle& o : pic.obstacles) drawObstacle(c, o);
  std::vector<LegendEntry> legend;
  if (pic.occupancy && pic.occupancy->count(maps::Cell::kOccupied) > 0)
    legend.push_back({"occupied (robot height)", kOccupied, LegendEntry::kBox});
  if (pic.occupancy && pic.occupancy->count(maps::Cell::kUnknown) > 0)
    legend.push_back({"unknown", kUnknown, LegendEntry::kBox});
  const auto hidden = [](const maps::Obstacle& o) { return o.hidden; };
  if (!std::all_of(pic.obstacles.begin(), pic.obstacles.end(), hidden))
    legend.push_back({"obstacle outline", kObstacle, LegendEntry::kOutline});
  if (std::any_of(pic.obstacles.begin(), pic.obstacles.end(), hidden))
    legend.push_back({"hidden obstacle (seen late)", kObstacle, LegendEntry::kDashedOutline});
  const std::vector<LegendEntry> path_entries = drawPaths(c, pic);

  for (std::size_t i = 0; i < pic.targets.size(); ++i) {
    const auto p = c.px(pic.targets[i].x(), pic.targets[i].y());
    c.color(kTarget, 0.25);
    cairo_arc(cr, p.x(), p.y(), 0.25 * scale, 0, 2 * M_PI);
    cairo_fill(cr);
    c.color(kTarget);
    cairo_arc(cr, p.x(), p.y(), 5, 0, 2 * M_PI);
    cairo_fill(cr);
    c.text(p.x() + 8, p.y() - 8, "T" + std::to_string(i + 1), 13, true);
  }
  if (!pic.targets.empty()) legend.push_back({"target", kTarget, LegendEntry::kDot});
  if (pic.start) {
    drawBody(c, pic.robot, *pic.start, kStart, 0.35);
    c.color(kStart);
    drawArrow(c, geometry::compose(*pic.start, geometry::Pose2{pic.robot.length() / 2, 0, 0}), 0.3);
    legend.push_back({"start pose", kStart, LegendEntry::kOutline});
  }
  legend.insert(legend.end(), path_entries.begin(), path_entries.end());
  drawAnnotations(c, pic);

  c.color({0.05, 0.05, 0.05});
  c.text(kLeft, 30, pic.title, 17, true);
  drawScaleBar(c, kTop + size.y() * scale + 40);
  drawLegend(c, legend, kLeft + size.x() * scale + 24, kTop + 14);

  cairo_destroy(cr);
  const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": could not write the PNG (" + cairo_status_to_string(status) + ")");
  return {width, height};
}

}  // namespace s2t::render
