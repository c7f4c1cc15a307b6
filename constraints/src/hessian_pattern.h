#pragma once
// The lower triangle of a sparse Lagrangian Hessian as Ipopt takes it (private to
// constraints/): entries in the order they were first added, found again by (row, column),
// shared by the dense and the knot projection problems. Not thread-safe to modify; const use is.

#include <Eigen/Core>
#include <algorithm>
#include <coin/IpTypes.hpp>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace s2t::constraints::detail {

class HessianPattern {
 public:
  using Index = Ipopt::Index;

  /// The entry (max(r, c), min(r, c)); adding one that is there already does nothing.
  void add(Index r, Index c) {
    const Index row = std::max(r, c), column = std::min(r, c);
    if (!index_.emplace(key(row, column), static_cast<Index>(rows_.size())).second) return;
    rows_.push_back(row);
    columns_.push_back(column);
  }
  /// What a chord's sideways row (knot_arc.h's chordLateral) of the poses at variables
  /// first..first+5 couples: each heading with the positions and headings of both poses.
  void addChordLateral(Index first) {
    for (Index t : {first + 2, first + 5})
      for (Index v = first; v < first + 6; ++v) add(t, v);
  }
  /// The position of entry (r, c) in values; it must have been added.
  Index entry(Index r, Index c) const { return index_.at(key(std::max(r, c), std::min(r, c))); }
  /// values[entry] += weight * h(p, q) over the lower triangle of the 6 x 6 symmetric h of the
  /// variables first..first+5, its zeros skipped (they need not have been added).
  void addBlock(Ipopt::Number* values, Index first, const Eigen::Matrix<double, 6, 6>& h, double weight) const {
    for (Index p = 0; p < 6; ++p)
      for (Index q = 0; q <= p; ++q)
        if (h(p, q) != 0.0) values[entry(first + p, first + q)] += weight * h(p, q);
  }
  std::size_t size() const { return rows_.size(); }
  Index row(std::size_t e) const { return rows_[e]; }
  Index column(std::size_t e) const { return columns_[e]; }
  /// The structure, for Ipopt's eval_h with values == nullptr.
  void copyTo(Index* rows, Index* columns) const {
    std::copy(rows_.begin(), rows_.end(), rows);
    std::copy(columns_.begin(), columns_.end(), columns);
  }

 private:
  static long long key(Index r, Index c) { return (static_cast<long long>(r) << 32) | static_cast<unsigned>(c); }
  std::vector<Index> rows_, columns_;
  std::unordered_map<long long, Index> index_;
};

}  // namespace s2t::constraints::detail
