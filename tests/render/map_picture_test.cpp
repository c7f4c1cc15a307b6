#include "render/map_picture.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include "maps/map_error.h"
#include "maps/scenario.h"
#include "render/path_file.h"

namespace s2t::render {
namespace {

/// The RGB of one pixel of a PNG file, read back with Cairo.
struct Png {
  explicit Png(const std::string& path) : surface(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(surface); }
  bool ok() const { return cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface); }
  int height() const { return cairo_image_surface_get_height(surface); }
  uint32_t at(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(surface);
    return *reinterpret_cast<const uint32_t*>(data + y * cairo_image_surface_get_stride(surface) + 4 * x) & 0xffffff;
  }
  cairo_surface_t* surface;
};

TEST(MapPicture, DrawsObstaclesWhereTheyAre) {
  const maps::Scenario s = maps::parseScenario(R"({"format": "s2t-scenario", "version": 1,
      "area": {"min": [0, 0], "max": [4, 4]}, "start": [0.5, 0.5, 0],
      "obstacles": [{"type": "box", "center": [2, 2], "size": [1, 1], "height": 1}]})");
  const std::string out = testing::TempDir() + "picture.png";
  const Eigen::Vector2i size = writePng(pictureOf(s), out, {50.0});
  const Png png(out);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), size.x());
  EXPECT_EQ(png.height(), size.y());
  // 50 px per metre, the area's top-left corner at (56, 48): (2, 2) m is pixel (156, 148).
  EXPECT_EQ(png.at(156, 148), 0x4c4c4cu);           // inside the box: occupied grey (0.30)
  EXPECT_EQ(png.at(56 + 175, 48 + 25), 0xffffffu);  // (3.5, 3.5) m: free, white
}

TEST(MapPicture, PathFileParsesAndRefusesBadInput) {
  const PathFile f = parsePathFile(
      R"({"title": "t", "paths": [[[0, 0, 0], [1, 0, 0]], {"label": "a", "style": "bold", "poses": [[0, 0, 1]]}]})",
      "p.json");
  ASSERT_EQ(f.paths.size(), 2u);
  EXPECT_EQ(f.paths[1].style, PathStyle::kBold);
  EXPECT_EQ(f.paths[0].poses.size(), 2u);
  EXPECT_THROW(parsePathFile(R"({"paths": [{"poses": [[0, 0]]}]})", "p.json"), maps::MapError);
  EXPECT_THROW(parsePathFile(R"({"paths": [{"style": "shiny", "poses": []}]})", "p.json"), maps::MapError);
  EXPECT_THROW(parsePathFile(R"({"paths": [], "colour": 1})", "p.json"), maps::MapError);
  EXPECT_THROW(parsePathFile("[", "p.json"), maps::MapError);
  EXPECT_THROW(loadPathFile("/nonexistent/paths.json"), maps::MapError);
}

TEST(MapPicture, UnwritablePathGivesAClearError) {
  MapPicture pic;
  try {
    writePng(pic, "/nonexistent/dir/x.png");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace s2t::render
