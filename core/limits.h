#pragma once
// The project's input limits, in one place: every reader and the planner
// enforce them, and docs/RELIABILITY.md ("Limits") states them for users. A
// value outside its limit is answered with a status or an Error naming the
// field, never a crash, a hang or memory without bound.
//
// Units: bytes, metres, radians, counts. Plain constants; thread-safe.

#include <cstddef>

namespace s2t::core::limits {

// Files: read at most this many bytes; a longer file (or an endless stream such
// as /dev/zero) is refused after reading one byte more.
inline constexpr std::size_t kMaxMapFileBytes = 256u << 20;      ///< .bt / .ot
inline constexpr std::size_t kMaxScenarioFileBytes = 4u << 20;   ///< scenario JSON
inline constexpr std::size_t kMaxModelFileBytes = 256u << 20;    ///< DLM model file
inline constexpr std::size_t kMaxCommandBytes = 1000;            ///< one command (PlanQuery::command)
inline constexpr std::size_t kMaxBatchLineBytes = 4096;          ///< one line of a batch file
inline constexpr std::size_t kMaxBatchLineSkipBytes = 1u << 20;  ///< rest of an overlong line skipped
// Maps.
inline constexpr double kMinResolution = 0.01;       ///< m, voxel edge (scenario and .bt/.ot)
inline constexpr double kMaxResolution = 1.0;        ///< m
inline constexpr double kMaxCells = 4.0e7;           ///< floor cells of a map (area / resolution^2)
inline constexpr double kMaxVoxels = 2.0e7;          ///< voxels a scenario's tree is built from
inline constexpr std::size_t kMaxObstacles = 1000;   ///< obstacles of one scenario
inline constexpr double kMaxObstacleHeight = 100.0;  ///< m
inline constexpr double kMaxRobotSize = 10.0;        ///< m, robot length, width, height
/// OctoMap addresses 2^15 voxels either side of the origin: a map must lie within
/// this many voxels of it (at 0.05 m, 1638 m), with a margin for the slice's rim.
inline constexpr double kMaxVoxelsFromOrigin = 32000.0;
// Poses and commands.
inline constexpr double kMaxFreeSpaceCoordinate = 1000.0;  ///< m, |x|, |y| of a start with no map
inline constexpr double kMaxTimeout = 600.0;               ///< s, PlanQuery::timeout_s
inline constexpr double kMaxDistance = 12.0;               ///< m, one distance of a command (COMMANDS.md)
inline constexpr double kMaxAngleDeg = 360.0;              ///< degrees, one angle of a command

}  // namespace s2t::core::limits
