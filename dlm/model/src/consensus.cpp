#include "dlm/model/consensus.h"

#include <algorithm>
#include <cmath>

namespace s2t::dlm::model {
namespace {

double median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2) return v[mid];
  return (v[mid] + *std::max_element(v.begin(), v.begin() + mid)) / 2.0;
}

/// The median of the samples' headings at pose i, taken as offsets from their
/// circular mean: a median, like the positions' (the mean heading of a few
/// early and a few late turners lies between them, where no driver is), and
/// still right across +-pi, where unwrapped headings of 3.1 and -3.1 would
/// have a median near 0.
double circularMean(const std::vector<geometry::Path2>& trajectories, std::size_t i) {
  double c = 0, s = 0;
  for (const geometry::Path2& t : trajectories) {
    c += std::cos(t[i].theta);
    s += std::sin(t[i].theta);
  }
  return std::atan2(s, c);
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / v.size();
}

double circularMedian(const std::vector<geometry::Path2>& trajectories, std::size_t i) {
  const double mean = circularMean(trajectories, i);
  std::vector<double> offsets;
  for (const geometry::Path2& t : trajectories) offsets.push_back(geometry::wrapAngle(t[i].theta - mean));
  return mean + median(offsets);
}

}  // namespace

geometry::Path2 consensusOf(const std::vector<geometry::Path2>& trajectories, std::vector<double>* spread,
                            Centre centre) {
  geometry::Path2 out;
  if (trajectories.empty()) return out;
  const std::size_t H = trajectories.front().size();
  double heading = 0.0;
  for (std::size_t i = 0; i < H; ++i) {
    std::vector<double> xs, ys;
    for (const geometry::Path2& t : trajectories) {
      xs.push_back(t[i].x);
      ys.push_back(t[i].y);
    }
    if (centre == Centre::kMean) {
      heading += geometry::wrapAngle(circularMean(trajectories, i) - heading);
      out.push_back({mean(xs), mean(ys), heading});
    } else {
      heading += geometry::wrapAngle(circularMedian(trajectories, i) - heading);
      out.push_back({median(xs), median(ys), heading});
    }
  }
  if (spread) {
    spread->assign(H, 0.0);
    for (std::size_t i = 0; i < H; ++i) {
      for (const geometry::Path2& t : trajectories) (*spread)[i] += std::pow(geometry::distance(t[i], out[i]), 2);
      (*spread)[i] = std::sqrt((*spread)[i] / trajectories.size());
    }
  }
  return out;
}

}  // namespace s2t::dlm::model
