#include "constraints/src/knot_arc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace s2t::constraints::detail {
namespace {

using geometry::Pose2;

// b on the circle of radius r about the left of a, at arc angle `turn` (negative: reversing).
Pose2 onArc(const Pose2& a, double r, double turn) {
  const double cx = a.x - r * std::sin(a.theta), cy = a.y + r * std::cos(a.theta);
  const double phi = a.theta - M_PI / 2 + turn;
  return {cx + r * std::cos(phi), cy + r * std::sin(phi), a.theta + turn};
}

TEST(KnotArc, TheArcRunsFromKnotToKnotAndEveryChordFollowsItsMeanHeading) {
  const Pose2 a{1.0, 2.0, 0.3};
  for (const auto& [r, turn] : {std::pair{0.8, 0.5}, {2.0, -0.2}, {0.5, 1.2}, {1e6, 1e-7}}) {
    const Pose2 b = onArc(a, r, turn);
    EXPECT_NEAR(chordLateral(a, b), 0.0, 1e-9);
    const Pose2 start = arcPose(a, b, 0.0), end = arcPose(a, b, 1.0);
    EXPECT_NEAR(geometry::distance(start, a), 0.0, 1e-12);
    EXPECT_NEAR(geometry::distance(end, b), 0.0, 1e-9);
    EXPECT_NEAR(end.theta, b.theta, 1e-12);
    Pose2 previous = start;
    for (int k = 1; k <= 20; ++k) {
      const Pose2 p = arcPose(a, b, k / 20.0);
      // On the circle (a straight line for the huge radius), and drivable step by step.
      if (r < 100) {
        const double cx = a.x - r * std::sin(a.theta), cy = a.y + r * std::cos(a.theta);
        EXPECT_NEAR(std::hypot(p.x - cx, p.y - cy), r, 1e-9) << k;
      }
      EXPECT_NEAR(chordLateral(previous, p), 0.0, 1e-9) << k;
      previous = p;
    }
  }
  // A turn in place stays put; reversing along the same arc is as drivable.
  const Pose2 turned{a.x, a.y, a.theta + 0.6};
  EXPECT_NEAR(geometry::distance(arcPose(a, turned, 0.5), a), 0.0, 1e-12);
  const Pose2 back = onArc(a, 0.8, -0.4);
  const Pose2 behind{back.x, back.y, back.theta};
  EXPECT_NEAR(chordLateral(arcPose(a, behind, 0.3), arcPose(a, behind, 0.6)), 0.0, 1e-9);
}

TEST(KnotArc, DerivativesMatchCentralDifferences) {
  // Off the arc condition too (the iterates of Ipopt), and with a turn small enough for the series.
  const Pose2 cases[][2] = {{{0.0, 0.0, 0.2}, {0.3, 0.5, 0.9}}, {{1.0, -1.0, -0.1}, {0.7, -0.4, -0.1 + 2e-5}}};
  for (const auto& span : cases)
    for (double t : {0.0, 0.3, 0.77, 1.0}) {
      SpanJacobian j;
      arcPose(span[0], span[1], t, &j);
      Eigen::Matrix<double, 6, 1> g;
      Eigen::Matrix<double, 6, 6> h;
      chordLateral(span[0], span[1], &g, &h);
      for (int v = 0; v < 6; ++v) {
        const double step = 1e-6;
        Pose2 lo[2] = {span[0], span[1]}, hi[2] = {span[0], span[1]};
        double* lo_value[] = {&lo[0].x, &lo[0].y, &lo[0].theta, &lo[1].x, &lo[1].y, &lo[1].theta};
        double* hi_value[] = {&hi[0].x, &hi[0].y, &hi[0].theta, &hi[1].x, &hi[1].y, &hi[1].theta};
        *lo_value[v] -= step;
        *hi_value[v] += step;
        const Pose2 pl = arcPose(lo[0], lo[1], t), ph = arcPose(hi[0], hi[1], t);
        EXPECT_NEAR(j(0, v), (ph.x - pl.x) / (2 * step), 1e-6) << t << " " << v;
        EXPECT_NEAR(j(1, v), (ph.y - pl.y) / (2 * step), 1e-6) << t << " " << v;
        EXPECT_NEAR(j(2, v), (ph.theta - pl.theta) / (2 * step), 1e-6) << t << " " << v;
        EXPECT_NEAR(g[v], (chordLateral(hi[0], hi[1]) - chordLateral(lo[0], lo[1])) / (2 * step), 1e-6) << v;
        Eigen::Matrix<double, 6, 1> gl, gh;
        chordLateral(lo[0], lo[1], &gl);
        chordLateral(hi[0], hi[1], &gh);
        for (int w = 0; w < 6; ++w) EXPECT_NEAR(h(w, v), (gh[w] - gl[w]) / (2 * step), 1e-6) << w << " " << v;
      }
    }
}

TEST(KnotArc, ExpandingKnotsOnArcsKeepsTheKnotsAndTheirOrder) {
  geometry::Path2 reference;
  for (int i = 0; i <= 40; ++i) reference.push_back({0.05 * i, 0.0, 0.0});
  const KnotPath map(reference, 0.5, 0.4);
  geometry::Path2 knots = map.knotsOf(reference);
  // Bend the knots onto one circle of radius 2 m: every dense pose lands on it too.
  for (std::size_t j = 0; j < knots.size(); ++j)
    knots[j] = onArc({0, 0, 0}, 2.0, 0.05 * double(map.knotIndices()[j]) / 2.0);
  const geometry::Path2 dense = expandOnArcs(map, knots);
  ASSERT_EQ(dense.size(), reference.size());
  for (std::size_t j = 0; j < knots.size(); ++j)
    EXPECT_NEAR(geometry::distance(dense[map.knotIndices()[j]], knots[j]), 0, 1e-9);
  for (std::size_t i = 0; i < dense.size(); ++i) {
    EXPECT_NEAR(std::hypot(dense[i].x, dense[i].y - 2.0), 2.0, 1e-9) << i;
    if (i > 0) EXPECT_GT(dense[i].theta, dense[i - 1].theta) << i;
  }
}

}  // namespace
}  // namespace s2t::constraints::detail
