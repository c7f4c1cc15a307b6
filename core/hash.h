#pragma once
// The project's one checksum: 64-bit FNV-1a (Fowler, Noll, Vo) over bytes. It
// guards the dataset and model files, so its values are part of both formats
// and must never change. Pure function; thread-safe.

#include <cstddef>
#include <cstdint>

namespace s2t::core {

/// FNV-1a's standard 64-bit offset basis.
inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;

/// The basis the model file's format (version 1) was written with: one digit
/// short of the standard one, and kept, since every shipped model's checksum
/// depends on it.
inline constexpr std::uint64_t kModelFileBasis = 1469598103934665603ull;

/// FNV-1a of `n` bytes at `data`, starting from `basis`.
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t basis = kFnvOffsetBasis) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = basis;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace s2t::core
