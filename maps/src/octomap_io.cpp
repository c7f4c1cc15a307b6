#include "maps/octomap_io.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/bounded_read.h"
#include "core/limits.h"
#include "maps/map_error.h"

namespace s2t::maps {

namespace {

constexpr int kTreeDepth = 16;  // octomap's fixed depth: leaves sit at depth 16
constexpr char kBinaryMagic[] = "# Octomap OcTree binary file";
constexpr char kFullMagic[] = "# Octomap OcTree file";

enum class Format { kBinary, kFull };

struct Header {
  Format format = Format::kBinary;
  std::string id;
  long long size = -1;
  double resolution = 0.0;
  std::size_t data_offset = 0;
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string readFile(const std::string& path) {
  std::string bytes;
  const core::ReadOutcome outcome = core::readBounded(path, core::limits::kMaxMapFileBytes, bytes);
  if (outcome != core::ReadOutcome::kOk) throw MapError(path, core::describe(outcome, core::limits::kMaxMapFileBytes));
  return bytes;
}

Header parseHeader(const std::string& path, const std::string& bytes) {
  Header h;
  std::size_t pos = 0;
  auto nextLine = [&](std::string& line) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) return false;
    line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    return true;
  };
  std::string line;
  if (!nextLine(line)) throw MapError(path, "not an OctoMap file (no header line)");
  if (line.rfind(kBinaryMagic, 0) == 0)
    h.format = Format::kBinary;
  else if (line.rfind(kFullMagic, 0) == 0)
    h.format = Format::kFull;
  else
    throw MapError(path, "not an OctoMap file: the first line is not an OctoMap header");
  while (nextLine(line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "data") {
      h.data_offset = pos;
      break;
    }
    if (key == "id")
      fields >> h.id;
    else if (key == "size")
      fields >> h.size;
    else if (key == "res")
      fields >> h.resolution;
    else
      throw MapError(path, "unknown header field '" + key + "'");
    if (fields.fail()) throw MapError(path, "malformed header field '" + key + "'");
  }
  if (h.data_offset == 0) throw MapError(path, "truncated header: no 'data' line");
  if (h.id != "OcTree") throw MapError(path, "tree type '" + h.id + "' is not supported; expected OcTree");
  if (!(std::isfinite(h.resolution) && h.resolution > 0.0))
    throw MapError(path, "resolution must be a positive number");
  // Outside this range octomap's 16-bit keys either cover a few centimetres (the slice's
  // iterators then fail) or overflow the metric range.
  if (h.resolution < core::limits::kMinResolution || h.resolution > core::limits::kMaxResolution)
    throw MapError(path, "res: resolution " + std::to_string(h.resolution) + " m lies outside [" +
                             std::to_string(core::limits::kMinResolution) + ", " +
                             std::to_string(core::limits::kMaxResolution) + "] m (the limit)");
  if (h.size < 0) throw MapError(path, "header has no valid 'size'");
  if (h.size == 0) throw MapError(path, "the map is empty (0 nodes)");
  return h;
}

/// Walks the node stream the way octomap will, counting nodes; false when the
/// data ends early or a node below the leaf depth claims children.
class TreeWalker {
 public:
  TreeWalker(const std::string& bytes, std::size_t offset) : bytes_(bytes), pos_(offset) {}

  // Each walk counts the children it finds; the root is counted up front.
  bool walkBinary(int depth) {  // 2 bits per child: 01 occupied, 10 free, 11 inner
    if (pos_ + 2 > bytes_.size()) return false;
    const auto lo = static_cast<std::uint8_t>(bytes_[pos_]), hi = static_cast<std::uint8_t>(bytes_[pos_ + 1]);
    pos_ += 2;
    const std::uint16_t bits = static_cast<std::uint16_t>(lo | (hi << 8));
    int inner = 0;
    for (int i = 0; i < 8; ++i) {
      const unsigned pair = (bits >> (2 * i)) & 3u;
      if (pair != 0) ++nodes_;
      if (pair == 3) ++inner;
    }
    if (inner > 0 && depth + 1 >= kTreeDepth) return false;
    for (int i = 0; i < inner; ++i)
      if (!walkBinary(depth + 1)) return false;
    return true;
  }

  bool walkFull(int depth) {  // float value, then one byte of child flags
    if (pos_ + sizeof(float) + 1 > bytes_.size()) return false;
    float value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(float));
    if (!std::isfinite(value)) return false;
    const auto children = static_cast<std::uint8_t>(bytes_[pos_ + sizeof(float)]);
    pos_ += sizeof(float) + 1;
    if (children != 0 && depth >= kTreeDepth) return false;
    for (int i = 0; i < 8; ++i) {
      if (!(children >> i & 1u)) continue;
      ++nodes_;
      if (!walkFull(depth + 1)) return false;
    }
    return true;
  }

  long long nodes() const { return nodes_; }
  std::size_t position() const { return pos_; }

 private:
  const std::string& bytes_;
  std::size_t pos_;
  long long nodes_ = 1;
};

void validateData(const std::string& path, const std::string& bytes, const Header& h) {
  TreeWalker walker(bytes, h.data_offset);
  const bool ok = h.format == Format::kBinary ? walker.walkBinary(0) : walker.walkFull(0);
  if (!ok) throw MapError(path, "truncated or corrupt tree data");
  if (walker.nodes() != h.size)
    throw MapError(path, "corrupt tree data: header says " + std::to_string(h.size) + " nodes, data holds " +
                             std::to_string(walker.nodes()));
}

}  // namespace

std::shared_ptr<octomap::OcTree> loadOcTree(const std::string& path) {
  return parseOcTree(readFile(path), path);
}

std::shared_ptr<octomap::OcTree> parseOcTree(const std::string& bytes, const std::string& path) {
  if (bytes.empty()) throw MapError(path, "the file is empty");
  const Header header = parseHeader(path, bytes);
  validateData(path, bytes, header);

  auto tree = std::make_shared<octomap::OcTree>(header.resolution);
  std::istringstream data(bytes.substr(header.data_offset));
  if (header.format == Format::kBinary)
    tree->readBinaryData(data);
  else
    tree->readData(data);
  if (data.fail()) throw MapError(path, "octomap could not read the tree data");
  if (tree->size() == 0) throw MapError(path, "the map is empty (0 nodes)");
  return tree;
}

void saveOcTree(const octomap::OcTree& tree, const std::string& path) {
  bool ok = false;
  if (endsWith(path, ".bt"))
    ok = tree.writeBinaryConst(path);
  else if (endsWith(path, ".ot"))
    ok = tree.write(path);
  else
    throw MapError(path, "unknown map extension: use .bt or .ot");
  if (!ok) throw MapError(path, "could not write the map");
}

}  // namespace s2t::maps
