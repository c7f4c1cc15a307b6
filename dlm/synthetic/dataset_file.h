#pragma once
// The dataset file: a versioned, checksummed binary of a Dataset (dataset.h),
// the same bytes on every platform for the same Dataset.
//
// File format (little-endian), version kDatasetVersion:
//   "S2TDLMDS" | u32 version | u32 split | u64 seed | u32 H | f32 dt |
//   u32 #leaders | u32 #drivers | u32 #sessions | u32 #trajectories | u32 #utterances |
//   names (u16 length + bytes) of leaders, then drivers |
//   sessions (u16 leader, u16 driver, f32 x y theta start, u32 first trajectory, u32 count) |
//   trajectories (u32 session, u8 #steps, steps (u8 action, u8 magnitude, u8 direction stated,
//                 f32 distance, f32 angle), u8 moving poses, H x (f32 x, y, theta)) |
//   utterances (u32 trajectory, u8 origin 0 leader / 1 paraphrase, u16 length, bytes) |
//   u64 FNV-1a checksum of all bytes before it.
// deserialize() and readDataset() refuse a wrong magic, an unknown version, a
// truncated or corrupt file with a DatasetError saying which file and where.
// Thread safety: pure functions; a file is read or written by one caller.

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "dlm/synthetic/dataset.h"

namespace s2t::dlm::synthetic {

/// The file format version this build writes and reads.
constexpr std::uint32_t kDatasetVersion = 1;

/// A file (or bytes) that is not a dataset of this version, or is damaged.
class DatasetError : public core::Error {
 public:
  using core::Error::Error;
};

/// The file's bytes. Poses and values are stored as float32.
std::vector<std::uint8_t> serialize(const Dataset& dataset);
/// Parses bytes written by serialize(); throws DatasetError.
Dataset deserialize(const std::vector<std::uint8_t>& bytes);

/// File versions of the two above; throw DatasetError on I/O failure.
void writeDataset(const Dataset& dataset, const std::string& path);
Dataset readDataset(const std::string& path);

}  // namespace s2t::dlm::synthetic
