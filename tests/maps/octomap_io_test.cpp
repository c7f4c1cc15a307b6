#include "maps/octomap_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "maps/map_error.h"
#include "maps/scenario.h"

namespace s2t::maps {
namespace {

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string errorOf(const std::string& path) {
  try {
    loadOcTree(path);
  } catch (const MapError& e) {
    EXPECT_EQ(e.source(), path);
    return e.problem();
  }
  return "";
}

class OctomapIo : public testing::Test {
 protected:
  void SetUp() override { tree_ = buildOcTree(loadScenario(kScenarios + "single_target_one_obstacle.json")); }
  std::shared_ptr<octomap::OcTree> tree_;
};

void expectSameOccupancy(const octomap::OcTree& a, const octomap::OcTree& b) {
  EXPECT_EQ(a.getResolution(), b.getResolution());
  EXPECT_EQ(a.getNumLeafNodes(), b.getNumLeafNodes());
  std::size_t compared = 0;
  for (auto it = a.begin_leafs(), end = a.end_leafs(); it != end; ++it, ++compared) {
    const octomap::OcTreeNode* other = b.search(it.getKey());
    ASSERT_NE(other, nullptr);
    ASSERT_EQ(a.isNodeOccupied(*it), b.isNodeOccupied(other));
  }
  EXPECT_GT(compared, 100u);
}

TEST_F(OctomapIo, BinaryRoundTrips) {
  const std::string path = testing::TempDir() + "roundtrip.bt";
  saveOcTree(*tree_, path);
  const auto loaded = loadOcTree(path);
  expectSameOccupancy(*tree_, *loaded);
}

TEST_F(OctomapIo, FullFormatRoundTrips) {
  const std::string path = testing::TempDir() + "roundtrip.ot";
  saveOcTree(*tree_, path);
  const auto loaded = loadOcTree(path);
  expectSameOccupancy(*tree_, *loaded);
}

// The fuzz target and any caller holding a map in memory read bytes, not a path.
TEST_F(OctomapIo, BytesInMemoryReadAsTheFileAndNameTheirSource) {
  const std::string path = testing::TempDir() + "in_memory.bt";
  saveOcTree(*tree_, path);
  expectSameOccupancy(*tree_, *parseOcTree(readAll(path), "<memory>"));
  try {
    parseOcTree("hello", "<memory>");
    FAIL() << "five bytes of text read as a map";
  } catch (const MapError& e) {
    EXPECT_EQ(e.source(), "<memory>");
  }
}

TEST_F(OctomapIo, TruncatedFilesAreRefusedAtEveryLength) {
  for (const char* ext : {".bt", ".ot"}) {
    const std::string path = testing::TempDir() + "whole" + ext;
    saveOcTree(*tree_, path);
    const std::string bytes = readAll(path);
    const std::string cut = testing::TempDir() + "cut" + ext;
    // Every prefix, coarsely: the header, the data, and one byte short of whole.
    for (std::size_t len :
         {std::size_t(0), std::size_t(10), std::size_t(60), bytes.size() / 3, bytes.size() / 2, bytes.size() - 1}) {
      writeAll(cut, bytes.substr(0, len));
      EXPECT_NE(errorOf(cut), "") << ext << " cut at " << len << " of " << bytes.size();
    }
  }
}

TEST_F(OctomapIo, CorruptDataIsRefusedWithoutACrash) {
  const std::string path = testing::TempDir() + "corrupt.bt";
  saveOcTree(*tree_, path);
  std::string bytes = readAll(path);
  const std::size_t data = bytes.find("data\n") + 5;
  // All-ones bytes claim children everywhere: octomap alone would recurse past the leaves.
  for (std::size_t i = data; i < bytes.size(); ++i) bytes[i] = '\xff';
  writeAll(path, bytes);
  EXPECT_NE(errorOf(path).find("corrupt"), std::string::npos);

  writeAll(path, "# Octomap OcTree binary file\nid ColorOcTree\nsize 1\nres 0.1\ndata\n\x00\x00");
  EXPECT_NE(errorOf(path).find("not supported"), std::string::npos);
  writeAll(path, "# Octomap OcTree binary file\nid OcTree\nsize 1\nres -1\ndata\n");
  EXPECT_NE(errorOf(path).find("resolution"), std::string::npos);
  writeAll(path, "hello, I am not a map\n");
  EXPECT_NE(errorOf(path).find("not an OctoMap file"), std::string::npos);
}

TEST_F(OctomapIo, MissingAndEmptyMapsAreRefused) {
  EXPECT_NE(errorOf("/nonexistent/map.bt").find("cannot open"), std::string::npos);
  const std::string path = testing::TempDir() + "empty_tree.bt";
  octomap::OcTree empty(0.05);
  saveOcTree(empty, path);
  EXPECT_NE(errorOf(path).find("empty"), std::string::npos);
  EXPECT_THROW(saveOcTree(*tree_, testing::TempDir() + "map.png"), MapError);
}

}  // namespace
}  // namespace s2t::maps
