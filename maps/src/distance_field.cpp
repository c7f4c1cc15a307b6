#include "maps/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace s2t::maps {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// 1-D squared distance transform of sampled function f (Felzenszwalb &
/// Huttenlocher 2012): d[q] = min_p (q - p)^2 + f[p].
void transform1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0, first = 0;
  while (first < n && f[first] == kInf) ++first;
  if (first == n) {
    std::fill(d.begin(), d.end(), kInf);
    return;
  }
  v[0] = first;
  z[0] = -kInf;
  z[1] = kInf;
  auto intersect = [&](int q, int p) { return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p)); };
  for (int q = first + 1; q < n; ++q) {
    if (f[q] == kInf) continue;  // not a source: contributes no parabola
    double s = intersect(q, v[k]);
    while (s <= z[k]) s = intersect(q, v[--k]);  // z[0] = -inf stops this
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

/// Squared distance (in cells) from every cell to the nearest cell where
/// `source` is true.
std::vector<double> squaredDistance(const std::vector<bool>& source, int w, int h) {
  std::vector<double> grid(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) grid[i] = source[i] ? 0.0 : kInf;
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < w; ++x) {  // columns
    f.resize(h), d.resize(h);
    for (int y = 0; y < h; ++y) f[y] = grid[std::size_t(y) * w + x];
    transform1d(f, d, v, z);
    for (int y = 0; y < h; ++y) grid[std::size_t(y) * w + x] = d[y];
  }
  for (int y = 0; y < h; ++y) {  // rows
    f.resize(w), d.resize(w);
    for (int x = 0; x < w; ++x) f[x] = grid[std::size_t(y) * w + x];
    transform1d(f, d, v, z);
    for (int x = 0; x < w; ++x) grid[std::size_t(y) * w + x] = d[x];
  }
  return grid;
}

/// Catmull-Rom weights and their derivatives at t in [0, 1].
void cubicWeights(double t, double w[4], double dw[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2 * t2 - t);
  w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
  dw[0] = 0.5 * (-3 * t2 + 4 * t - 1);
  dw[1] = 0.5 * (9 * t2 - 10 * t);
  dw[2] = 0.5 * (-9 * t2 + 8 * t + 1);
  dw[3] = 0.5 * (3 * t2 - 2 * t);
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid, bool unknown_is_occupied, double max_distance) : grid_(grid) {
  const int w = grid.width(), h = grid.height();
  const double res = grid.resolution();
  if (max_distance <= 0.0) max_distance = std::hypot(w, h) * res;
  std::vector<bool> blocked(std::size_t(w) * h);
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      const Cell c = grid.at(ix, iy);
      blocked[index(ix, iy)] = c == Cell::kOccupied || (unknown_is_occupied && c == Cell::kUnknown);
    }
  std::vector<bool> open(blocked.size());
  std::transform(blocked.begin(), blocked.end(), open.begin(), [](bool b) { return !b; });
  const std::vector<double> to_obstacle = squaredDistance(blocked, w, h);
  const std::vector<double> to_free = squaredDistance(open, w, h);
  values_.resize(blocked.size());
  for (std::size_t i = 0; i < blocked.size(); ++i) {
    // Centre-to-centre distances minus half a cell: the boundary between a free
    // and an occupied cell is half a cell from either centre.
    const double d = blocked[i] ? -(std::sqrt(to_free[i]) - 0.5) * res : (std::sqrt(to_obstacle[i]) - 0.5) * res;
    values_[i] = std::clamp(d, -max_distance, max_distance);
  }
}

double DistanceField::value(int ix, int iy) const {
  return values_[index(std::clamp(ix, 0, grid_.width() - 1), std::clamp(iy, 0, grid_.height() - 1))];
}

double DistanceField::distance(const Eigen::Vector2d& p) const {
  Eigen::Vector2d unused;
  return distance(p, unused);
}

double DistanceField::distance(const Eigen::Vector2d& p, Eigen::Vector2d& gradient) const {
  const double res = grid_.resolution();
  // Continuous cell coordinates with cell centres on the integers, clamped so
  // that queries outside the grid read its border.
  const double u = std::clamp((p.x() - grid_.origin().x()) / res - 0.5, 0.0, grid_.width() - 1.0);
  const double v = std::clamp((p.y() - grid_.origin().y()) / res - 0.5, 0.0, grid_.height() - 1.0);
  const bool clamped_x = u != (p.x() - grid_.origin().x()) / res - 0.5;
  const bool clamped_y = v != (p.y() - grid_.origin().y()) / res - 0.5;
  const int iu = std::min(static_cast<int>(u), std::max(grid_.width() - 2, 0));
  const int iv = std::min(static_cast<int>(v), std::max(grid_.height() - 2, 0));
  double wx[4], dwx[4], wy[4], dwy[4];
  cubicWeights(u - iu, wx, dwx);
  cubicWeights(v - iv, wy, dwy);
  double d = 0.0, gx = 0.0, gy = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const double f = value(iu + i - 1, iv + j - 1);
      d += wx[i] * wy[j] * f;
      gx += dwx[i] * wy[j] * f;
      gy += wx[i] * dwy[j] * f;
    }
  gradient = Eigen::Vector2d(clamped_x ? 0.0 : gx / res, clamped_y ? 0.0 : gy / res);
  return d;
}

}  // namespace s2t::maps
