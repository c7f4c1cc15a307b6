#include "constraints/trajectory_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include "constraints/collision_checker.h"
#include "constraints/knot_path.h"
#include "maps/distance_field.h"
#include "maps/scenario.h"

namespace s2t::constraints {
namespace {

using geometry::Pose2;

// A 6 m x 4 m room with a 0.4 m box on the straight line from (0.5, 2) to (5.5, 2).
struct BoxWorld {
  maps::Scenario scenario = maps::parseScenario(R"({"format": "s2t-scenario", "version": 1,
      "area": {"min": [0, 0], "max": [6, 4]},
      "obstacles": [{"type": "box", "center": [3, 2], "size": [0.4, 0.4], "height": 1.0}]})");
  std::shared_ptr<octomap::OcTree> tree = maps::buildOcTree(scenario);
  std::shared_ptr<const FootprintClearance> clearance = std::make_shared<FootprintClearance>(
      std::make_shared<maps::DistanceField>(
          maps::sliceOcTree(*tree, scenario.robot.groundClearance(), scenario.robot.height(), scenario.area)),
      scenario.robot);
};

const BoxWorld& boxWorld() {
  static const BoxWorld w;
  return w;
}

geometry::Path2 straightPrior(double y = 2.0) {
  return geometry::densify({{0.5, y, 0.0}, {5.5, y, 0.0}}, 0.05, 0.4);
}

/// `prior` moved sideways and turned by smooth waves, so every Jacobian term is non-trivial.
geometry::Path2 wavy(geometry::Path2 prior) {
  for (std::size_t i = 0; i < prior.size(); ++i) {
    prior[i].y += 0.3 * std::sin(0.2 * double(i));
    prior[i].theta += 0.4 * std::cos(0.3 * double(i));
  }
  return prior;
}

TEST(TrajectoryProjection, JacobianPassesIpoptsDerivativeTest) {
  const TrajectoryProjection projection(boxWorld().clearance);
  for (Kinematics k : {Kinematics::kHolonomic, Kinematics::kDifferentialDrive}) {
    // Start off the prior and turned, so every term of the Jacobian is non-trivial.
    const geometry::Path2 prior = straightPrior(), guess = wavy(prior);
    ProjectionOptions o;
    o.variables = ProjectionVariables::kDensePoses;
    o.kinematics = k;
    o.derivative_test = true;
    o.max_iterations = 1;
    const ProjectionResult r = projection.project(prior, guess, o);
    EXPECT_TRUE(r.derivative_test_passed) << "kinematics " << int(k);
  }
}

TEST(TrajectoryProjection, APriorThroughABoxIsPushedOutAndStaysNearTheRestOfThePrior) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const geometry::Path2 prior = straightPrior();
  // Seed with a guess that passes above the box, as an OMPL path would.
  const geometry::Path2 guess{{0.5, 2.0, 0.0}, {2.3, 2.0, 0.0}, {3.0, 2.8, 0.0}, {3.7, 2.0, 0.0}, {5.5, 2.0, 0.0}};
  const ProjectionResult r = projection.project(prior, guess);
  ASSERT_TRUE(r.ok()) << r.message << " after " << r.iterations << " iterations, clearance " << r.min_clearance;
  ASSERT_EQ(r.path.size(), prior.size());
  EXPECT_GE(r.min_clearance, ProjectionOptions{}.margin - 1e-3);
  const CollisionChecker checker(boxWorld().tree, boxWorld().scenario.robot);
  EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free);
  EXPECT_EQ(r.path.front(), prior.front());
  EXPECT_EQ(r.path.back(), prior.back());
  for (std::size_t i = 0; i < prior.size(); ++i)
    if (std::abs(prior[i].x - 3.0) > 1.5) EXPECT_LT(geometry::distance(r.path[i], prior[i]), 0.10) << i;
  EXPECT_GT(r.iterations, 0);
}

// Ipopt reads ./ipopt.opt unless told not to: a file there must not change the projection.
TEST(TrajectoryProjection, AnIpoptOptionsFileInTheWorkingFolderIsNotRead) {
  const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "ipopt_opt_test";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "ipopt.opt") << "max_iter 0\n";  // read, it would stop every solve at once
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(folder);
  const TrajectoryProjection projection(boxWorld().clearance);
  const ProjectionResult r = projection.project(straightPrior(), straightPrior());
  std::filesystem::current_path(before);
  std::filesystem::remove_all(folder);
  EXPECT_TRUE(r.ok()) << r.message;
  EXPECT_GT(r.iterations, 0);
}

// Per-pose margins replace the scalar one pose by pose: the same values give the same
// solve, and a pose held farther off keeps its own margin.
TEST(TrajectoryProjection, PerPoseMarginsHoldPoseByPose) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const geometry::Path2 prior = straightPrior();
  const geometry::Path2 guess{{0.5, 2.0, 0.0}, {2.3, 2.0, 0.0}, {3.0, 2.8, 0.0}, {3.7, 2.0, 0.0}, {5.5, 2.0, 0.0}};
  ProjectionOptions scalar;
  scalar.margin = 0.2;
  ProjectionOptions uniform;
  uniform.margin = 0.0;  // not read: the vector replaces it
  uniform.margins.assign(prior.size(), 0.2);
  const ProjectionResult a = projection.project(prior, guess, scalar), b = projection.project(prior, guess, uniform);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.path, b.path);
  EXPECT_GE(b.min_clearance, 0.2 - 1e-3);

  // 0.06 everywhere but 0.3 on the poses beside the box (2.6 < x < 3.4 on the prior).
  ProjectionOptions ramp;
  ramp.margins.assign(prior.size(), 0.06);
  for (std::size_t i = 0; i < prior.size(); ++i)
    if (std::abs(prior[i].x - 3.0) < 0.4) ramp.margins[i] = 0.3;
  const ProjectionResult r = projection.project(prior, guess, ramp);
  ASSERT_TRUE(r.ok()) << r.message;
  double least_beside = 1e9;
  for (std::size_t i = 1; i + 1 < r.path.size(); ++i) {
    const double c = boxWorld().clearance->clearance(r.path[i]);
    EXPECT_GE(c, ramp.margins[i] - 1e-3) << i;
    if (ramp.margins[i] > 0.1) least_beside = std::min(least_beside, c);
  }
  EXPECT_GE(least_beside, 0.3 - 1e-3);
  EXPECT_LT(projection.project(prior, guess).min_clearance, 0.2);  // without them it hugs the box closer

  ProjectionOptions wrong;
  wrong.margins.assign(prior.size() - 1, 0.1);
  EXPECT_EQ(projection.project(prior, guess, wrong).status, ProjectionStatus::kBadInput);
  wrong.margins.assign(prior.size(), std::nan(""));
  EXPECT_EQ(projection.project(prior, guess, wrong).status, ProjectionStatus::kBadInput);
}

// A solve its iteration limit ends is usable when, and only when, its last iterate keeps every
// margin (checked here pose by pose) and drives without sideways motion: the planner keeps such
// a path rather than falling back to a smaller margin.
TEST(TrajectoryProjection, AnIterationLimitedIterateIsUsableExactlyWhenItIsFeasible) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const CollisionChecker checker(boxWorld().tree, boxWorld().scenario.robot);
  const geometry::Path2 prior = straightPrior();
  // Started above the box (feasible from the first iterate on, nearly) and through it (not).
  const std::vector<geometry::Path2> guesses{
      {{0.5, 2.0, 0.0}, {2.3, 2.0, 0.5}, {3.0, 2.8, 0.0}, {3.7, 2.0, -0.5}, {5.5, 2.0, 0.0}}, prior};
  for (Kinematics k : {Kinematics::kHolonomic, Kinematics::kDifferentialDrive}) {
    int feasible_cuts = 0, infeasible_cuts = 0;
    for (int limit = 1; limit <= 30; ++limit)
      for (const geometry::Path2& guess : guesses) {
        ProjectionOptions o;
        o.kinematics = k;
        o.max_iterations = limit;
        o.stall_tolerance = 0;  // only the limit ends these solves early
        const ProjectionResult r = projection.project(prior, guess, o);
        if (r.status != ProjectionStatus::kMaxIterations) continue;
        bool keeps = true;
        for (std::size_t i = 1; i + 1 < r.path.size(); ++i)
          keeps = keeps && boxWorld().clearance->clearance(r.path[i]) >= o.margin - 1e-5;
        if (!keeps) EXPECT_FALSE(r.feasible) << "limit " << limit;
        EXPECT_EQ(r.usable(), r.feasible) << "limit " << limit;
        if (r.feasible) {
          EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free) << "limit " << limit;
          if (k == Kinematics::kDifferentialDrive) EXPECT_LT(r.max_lateral, 1e-4) << "limit " << limit;
        }
        ++(r.feasible ? feasible_cuts : infeasible_cuts);
      }
    EXPECT_GT(feasible_cuts, 0) << "kinematics " << int(k);
    EXPECT_GT(infeasible_cuts, 0) << "kinematics " << int(k);
  }
}

// Both problems: the knots' arcs (the default) and one row per dense segment (kDensePoses).
TEST(TrajectoryProjection, DifferentialDriveHasNoSidewaysMotion) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const CollisionChecker checker(boxWorld().tree, boxWorld().scenario.robot);
  const geometry::Path2 prior = straightPrior();
  const geometry::Path2 guess{{0.5, 2.0, 0.0}, {2.3, 2.0, 0.5}, {3.0, 2.8, 0.0}, {3.7, 2.0, -0.5}, {5.5, 2.0, 0.0}};
  for (ProjectionVariables v : {ProjectionVariables::kKnots, ProjectionVariables::kDensePoses}) {
    ProjectionOptions o;
    o.kinematics = Kinematics::kDifferentialDrive;
    o.variables = v;
    const ProjectionResult r = projection.project(prior, guess, o);
    ASSERT_TRUE(r.ok()) << r.message << " after " << r.iterations << " iterations, clearance " << r.min_clearance;
    EXPECT_LT(r.max_lateral, 1e-4) << int(v);
    EXPECT_GE(r.min_clearance, o.margin - 1e-3) << int(v);
    EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free) << int(v);
    EXPECT_EQ(r.path.front(), prior.front());
    EXPECT_EQ(r.path.back(), prior.back());
    // A knot every 0.1 m of the 5 m (arc_knot_spacing): about half the dense problem's variables.
    if (v == ProjectionVariables::kKnots) EXPECT_LE(r.variables, 3 * 51);
  }
  // The holonomic answer to the same problem slides sideways.
  const ProjectionResult h = projection.project(prior, guess);
  EXPECT_GT(h.max_lateral, 1e-3);
}

TEST(TrajectoryProjection, WrappedHeadingsAreUnwrappedNotSpunRound) {
  // Facing -x and crossing the +-pi seam: as wrapped poses the heading jumps by 2 pi.
  geometry::Path2 prior;
  for (int i = 0; i <= 40; ++i) prior.push_back({1.0 + 0.1 * i, 1.0, geometry::wrapAngle(M_PI - 0.1 + 0.005 * i)});
  const ProjectionResult r = TrajectoryProjection(boxWorld().clearance).project(prior, {});
  ASSERT_TRUE(r.ok()) << r.message;
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_LT(std::abs(r.path[i].theta - r.path[i - 1].theta), 0.05) << i;
  for (std::size_t i = 0; i < r.path.size(); ++i) EXPECT_LT(geometry::angularDistance(r.path[i], prior[i]), 1e-3) << i;
}

TEST(TrajectoryProjection, BadInputIsAStatus) {
  const TrajectoryProjection projection(boxWorld().clearance);
  EXPECT_EQ(projection.project({{1, 1, 0}}, {}).status, ProjectionStatus::kBadInput);
  EXPECT_EQ(projection.project({{1, 1, 0}, {std::nan(""), 1, 0}}, {}).status, ProjectionStatus::kBadInput);
  EXPECT_THROW(TrajectoryProjection(nullptr), std::invalid_argument);
}

TEST(TrajectoryProjection, CancelAndDeadlineStopTheSolve) {
  const TrajectoryProjection projection(boxWorld().clearance);
  std::atomic<bool> cancel{true};
  ProjectionOptions o;
  o.cancel = &cancel;
  EXPECT_EQ(projection.project(straightPrior(), {}, o).status, ProjectionStatus::kCancelled);
  ProjectionOptions d;
  d.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_EQ(projection.project(straightPrior(), {}, d).status, ProjectionStatus::kTimedOut);
}

TEST(TrajectoryProjection, ConcurrentSolvesAreSerialisedAndAgree) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const geometry::Path2 guess{{0.5, 2.0, 0.0}, {3.0, 2.8, 0.0}, {5.5, 2.0, 0.0}};
  ProjectionResult a, b;
  std::thread t1([&] { a = projection.project(straightPrior(), guess); });
  std::thread t2([&] { b = projection.project(straightPrior(), guess); });
  t1.join();
  t2.join();
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a.path, b.path);
}

// The knot problem (the default): a prior through the box ends collision-free by an independent
// FCL check at 1 cm, every dense pose keeps the margin, with far fewer variables than the dense
// problem has, and the same answer twice.
TEST(TrajectoryProjection, KnotProjectionOfAPriorThroughABoxIsFreeWithFarFewerVariables) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const geometry::Path2 prior = straightPrior();
  const geometry::Path2 guess{{0.5, 2.0, 0.0}, {2.3, 2.0, 0.0}, {3.0, 2.8, 0.0}, {3.7, 2.0, 0.0}, {5.5, 2.0, 0.0}};
  const CollisionChecker checker(boxWorld().tree, boxWorld().scenario.robot);
  ASSERT_FALSE(checker.checkPath(prior, 0.01).collision_free);  // the prior does cross the box
  for (double margin : {0.06, 0.15}) {
    ProjectionOptions o;
    o.margin = margin;
    const ProjectionResult r = projection.project(prior, guess, o);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.path.size(), prior.size());
    EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free) << margin;
    for (std::size_t i = 1; i + 1 < r.path.size(); ++i)
      EXPECT_GE(boxWorld().clearance->clearance(r.path[i]), margin - 1e-4) << i;
    EXPECT_EQ(r.path.front(), prior.front());
    EXPECT_EQ(r.path.back(), prior.back());
    // 5 m at 0.25 m: 21 knots, 63 variables, against 3 per dense pose.
    EXPECT_LE(r.variables, 3 * 22);
    EXPECT_LT(r.variables * 4, 3 * static_cast<int>(prior.size()));
    EXPECT_LT(r.constrained_poses, static_cast<int>(prior.size()) - 2);  // rows only near the box
    // ... and only for the circles near it: the back circle of a body whose front reaches the
    // box is about half a metre behind it.
    EXPECT_LT(r.clearance_rows, 3 * r.constrained_poses);
    const ProjectionResult again = projection.project(prior, guess, o);
    EXPECT_EQ(again.path, r.path);
    EXPECT_EQ(again.iterations, r.iterations);
  }
  ProjectionOptions dense;
  dense.variables = ProjectionVariables::kDensePoses;
  const ProjectionResult d = projection.project(prior, guess, dense);
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_EQ(d.variables, 3 * static_cast<int>(prior.size()));
  // Away from the box both answers are the prior's, near it the knot answer is no farther off.
  double knot_stray = 0, dense_stray = 0;
  const ProjectionResult k = projection.project(prior, guess);
  for (std::size_t i = 0; i < prior.size(); ++i) {
    knot_stray += geometry::distance(k.path[i], prior[i]);
    dense_stray += geometry::distance(d.path[i], prior[i]);
  }
  EXPECT_LT(knot_stray, 1.25 * dense_stray);
  // A spacing that is not finite makes every pose a knot: the dense problem's size, still solved.
  ProjectionOptions every;
  every.knot_spacing = std::numeric_limits<double>::infinity();
  const ProjectionResult e = projection.project(prior, guess, every);
  EXPECT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(e.variables, 3 * static_cast<int>(prior.size()));
}

TEST(TrajectoryProjection, KnotProblemPassesIpoptsDerivativeTest) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const geometry::Path2 prior = straightPrior(), guess = wavy(prior);
  for (Kinematics k : {Kinematics::kHolonomic, Kinematics::kDifferentialDrive}) {
    ProjectionOptions o;
    o.kinematics = k;
    // The holonomic spacing for the arcs too: at 0.1 m the stiff smoothness term's forward
    // differences (Ipopt's checker) are off by 2e-4 relative in the objective's gradient, which is
    // exact (quadratic); KnotArc.DerivativesMatchCentralDifferences checks the arcs themselves.
    o.arc_knot_spacing = o.knot_spacing;
    o.derivative_test = true;
    o.max_iterations = 1;
    o.seed_from_prior = false;  // start at the wavy guess: every Jacobian entry non-trivial
    o.constraint_band = std::numeric_limits<double>::infinity();  // every free pose has rows
    const ProjectionResult r = projection.project(prior, guess, o);
    EXPECT_TRUE(r.derivative_test_passed) << "kinematics " << int(k);
    EXPECT_EQ(r.constrained_poses, static_cast<int>(prior.size()) - 2);
    EXPECT_EQ(r.clearance_rows, 3 * r.constrained_poses);  // every circle of every free pose
    EXPECT_LT(r.variables, 3 * static_cast<int>(prior.size()) / 4);
  }
}

// With a band of minus infinity no pose starts with rows: the first solve (no constraints at all)
// gives the prior back, through the box; its poses below the margin join in the next round, and
// the answer keeps the margin at every dense pose.
TEST(TrajectoryProjection, KnotRoundsAddTheDensePosesThatFellBelowTheMargin) {
  const TrajectoryProjection projection(boxWorld().clearance);
  const geometry::Path2 prior = straightPrior();
  const geometry::Path2 guess{{0.5, 2.0, 0.0}, {2.3, 2.0, 0.0}, {3.0, 2.8, 0.0}, {3.7, 2.0, 0.0}, {5.5, 2.0, 0.0}};
  ProjectionOptions o;
  o.margin = 0.15;
  o.constraint_band = -std::numeric_limits<double>::infinity();
  const ProjectionResult r = projection.project(prior, guess, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GE(r.rounds, 2);
  for (std::size_t i = 1; i + 1 < r.path.size(); ++i)
    EXPECT_GE(boxWorld().clearance->clearance(r.path[i]), o.margin - 1e-4) << i;
  // One round only: a pose left below its margin is a failure for the caller's fallback, not ok.
  o.max_rounds = 1;
  const ProjectionResult one = projection.project(prior, guess, o);
  EXPECT_FALSE(one.ok());
  EXPECT_EQ(one.status, ProjectionStatus::kFailed);
}

TEST(KnotPath, KnotsAreReferencePosesAndTheMapIsConvex) {
  const geometry::Path2 dense = straightPrior();  // 5 m at 5 cm: 101 poses
  const KnotPath knots(dense, 0.25, 0.4);
  EXPECT_EQ(knots.poses(), dense.size());
  EXPECT_EQ(knots.knots(), 21u);
  EXPECT_EQ(knots.knotIndices().front(), 0u);
  EXPECT_EQ(knots.knotIndices().back(), dense.size() - 1);
  // The prior is straight, so its knots give it back exactly.
  const geometry::Path2 back = knots.expand(knots.knotsOf(dense));
  for (std::size_t i = 0; i < dense.size(); ++i) EXPECT_LT(geometry::distance(back[i], dense[i]), 1e-12) << i;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    EXPECT_GE(knots.weight(i), 0.0);
    EXPECT_LE(knots.weight(i), 1.0);
  }
  EXPECT_EQ(KnotPath(dense, 0.0, 0.4).knots(), dense.size());  // no spacing: every pose a knot
  EXPECT_THROW(KnotPath({{0, 0, 0}}, 0.25, 0.4), std::invalid_argument);
}

}  // namespace
}  // namespace s2t::constraints
