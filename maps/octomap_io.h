#pragma once
// Loading and saving OctoMap files: `.bt` (binary, occupancy only) and `.ot`
// (full node values), the formats octovis and the ROS tools already read.
//
// Loading never trusts the file: octomap's own readers recurse without a depth
// limit and read past the end of truncated data, so a corrupt file can hang or
// crash them. The bytes are first walked here with depth and length checks,
// and only a well-formed tree is handed to octomap.

#include <octomap/OcTree.h>

#include <memory>
#include <string>

namespace s2t::maps {

/// Reads a `.bt` or `.ot` file (chosen by its header, not its name).
/// Throws MapError naming the file and the problem for a missing, unreadable,
/// truncated or corrupt file, an unsupported tree type, or an empty map.
std::shared_ptr<octomap::OcTree> loadOcTree(const std::string& path);

/// The same from the bytes of such a file, already in memory; `source` names
/// them in errors (a file's path, "<stdin>"). Throws MapError as loadOcTree.
std::shared_ptr<octomap::OcTree> parseOcTree(const std::string& bytes, const std::string& source);

/// Writes `tree` as `.bt` or `.ot`, chosen by the extension of `path`.
/// Throws MapError for an unknown extension or a failed write.
void saveOcTree(const octomap::OcTree& tree, const std::string& path);

}  // namespace s2t::maps
