// Issue 16's findings in the planner: each answered with a status, never a
// crash, a hang, or an answer that silently depends on the deadline.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/utf8.h"
#include "maps/map_error.h"
#include "maps/octomap_io.h"
#include "maps/scenario.h"
#include "planning/plan_json.h"
#include "planning/planner.h"
#include "planning/reachability.h"
#include "planning/test_priors.h"

namespace s2t::planning {
namespace {

using geometry::Path2;
using geometry::Pose2;

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

using testing_support::straight;
using testing_support::straightPrior;

const maps::Scenario& oneObstacle() {
  static const maps::Scenario s = maps::loadScenario(kScenarios + "single_target_one_obstacle.json");
  return s;
}

std::shared_ptr<const World> oneObstacleWorld() {
  static const auto w = World::fromScenario(oneObstacle());
  return w;
}

TEST(Reliability, WithNoMapAFarStartIsABadRequestNamingTheStart) {
  const Planner planner(nullptr, nullptr);
  for (double far : {1e4, 5001.0, -2e5}) {
    PlanQuery q;
    q.start = {far, 0, 0};
    const PlanResult r = planner.planWithPrior(q, straightPrior(2.0));
    EXPECT_EQ(r.status, PlanStatus::kBadRequest) << far;
    EXPECT_NE(r.error.find("start"), std::string::npos) << r.error;
  }
  PlanQuery near;
  near.start = {999, -999, 0};
  EXPECT_EQ(planner.planWithPrior(near, straightPrior(2.0)).status, PlanStatus::kOk);
}

TEST(Reliability, AMapFileWithAResolutionOutsideTheLimitIsABadMapNotACrash) {
  const std::string path = testing::TempDir() + "/tiny_res.bt";
  maps::saveOcTree(*maps::buildOcTree(oneObstacle()), path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  std::string text = b.str();
  const std::size_t at = text.find("\nres ");
  text.replace(at, text.find('\n', at + 1) - at, "\nres 1e-05");
  in.close();
  std::ofstream(path, std::ios::binary) << text;
  EXPECT_THROW(World::load(path), maps::MapError);
}

TEST(Reliability, ANonFiniteOrOutOfRangeTimeoutIsABadRequest) {
  const Planner planner(oneObstacleWorld(), nullptr);
  for (double t : {std::nan(""), std::numeric_limits<double>::infinity(), -1.0, 0.0, 1e9}) {
    PlanQuery q;
    q.start = oneObstacle().start;
    q.timeout_s = t;
    const PlanResult r = planner.planWithPrior(q, straightPrior(2.0));
    EXPECT_EQ(r.status, PlanStatus::kBadRequest) << t;
    EXPECT_NE(r.error.find("timeout_s"), std::string::npos) << r.error;
  }
}

// Whatever the deadline, an ok answer is the answer with time to finish; an answer the
// deadline cut short says so (deadline cut: projected and verified; else timed out, no path).
TEST(Reliability, ADeadlineNeverChangesAnOkAnswer) {
  const Planner planner(oneObstacleWorld(), nullptr);
  PlanQuery q;
  q.start = oneObstacle().start;
  q.seed = 3;
  q.timeout_s = 60;
  const PlanResult full = planner.planWithPrior(q, straightPrior(5.0));
  ASSERT_EQ(full.status, PlanStatus::kOk) << full.error;
  ASSERT_FALSE(full.prior_was_free);  // the box is in the way: OMPL and Ipopt both run
  int cut = 0;
  for (double t : {0.01, 0.02, 0.03, 0.05, 0.08, 0.1, 0.15, 0.2, 0.3}) {
    q.timeout_s = t;
    const PlanResult r = planner.planWithPrior(q, straightPrior(5.0));
    if (r.status == PlanStatus::kOk) {
      EXPECT_EQ(r.path, full.path) << "timeout " << t << ": an ok answer differs from the unhurried one";
    } else if (r.status == PlanStatus::kDeadlineCut) {
      ++cut;
      EXPECT_TRUE(oneObstacleWorld()->pathFree(r.path, 0.02)) << t;
      EXPECT_FALSE(r.ok());
      EXPECT_TRUE(r.hasPath());
    } else {
      ++cut;
      EXPECT_EQ(r.status, PlanStatus::kTimedOut) << t << ": " << toString(r.status);
      EXPECT_TRUE(r.path.empty());
    }
  }
  EXPECT_GT(cut, 0);  // the shortest deadlines do cut this plan
}

TEST(Reliability, TheBodyStaysInsideTheAreaAndClearanceCountsTheEdge) {
  const auto w = oneObstacleWorld();
  const geometry::Area& a = w->area();
  // The centre inside, a corner outside: not free.
  EXPECT_FALSE(w->isFree({a.max.x() - 0.1, 4.0, 0.0}));
  EXPECT_TRUE(w->isFree({a.max.x() - 0.5, 4.0, 0.0}));
  // Clearance is bounded by the edge: no pose has more than half the area's width.
  EXPECT_LT(w->clearance()->clearance({4.0, 7.0, 0.0}), 1.0);
  // A path's clearance far from the box is the way to the edge (1 m away), not to the box.
  PlanQuery q;
  q.start = {1.5, 7.0, 0.0};
  const PlanResult r = Planner(w, nullptr).planWithPrior(q, straightPrior(1.0));
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_LT(r.min_clearance, 1.0);
  EXPECT_GT(r.min_clearance, 0.5);
  // A prior that runs along the edge is moved inside, never outside.
  PlanQuery edge;
  edge.start = {1.0, a.max.y() - 0.5, 0.0};
  const PlanResult e = Planner(w, nullptr).planWithPrior(edge, straightPrior(2.0, 0.45));
  ASSERT_TRUE(e.hasPath()) << e.error;
  for (const Pose2& p : e.path) EXPECT_TRUE(w->bodyInside(p)) << p.x << ", " << p.y;
}

TEST(Reliability, AGoalOutsideTheAreaIsSaidSo) {
  PlanQuery q;
  q.start = oneObstacle().start;
  const PlanResult r = Planner(oneObstacleWorld(), nullptr).planWithPrior(q, straightPrior(9.0));
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_NE(r.error.find("outside the map's area"), std::string::npos) << r.error;
  EXPECT_EQ(r.error.find("inside an obstacle"), std::string::npos) << r.error;
}

TEST(Reliability, AnEnclosedGoalIsNoPathAtOnce) {
  const maps::Scenario s = maps::parseScenario(R"({"format": "s2t-scenario", "version": 1,
      "area": {"min": [0, 0], "max": [8, 4]}, "start": [1, 2, 0],
      "obstacles": [{"type": "box", "center": [5, 3.3], "size": [2.4, 0.4], "height": 1},
                    {"type": "box", "center": [5, 0.7], "size": [2.4, 0.4], "height": 1},
                    {"type": "box", "center": [4, 2], "size": [0.4, 3.0], "height": 1},
                    {"type": "box", "center": [6, 2], "size": [0.4, 3.0], "height": 1}]})");
  const auto world = World::fromScenario(s);
  EXPECT_TRUE(provablyUnreachable(*world, s.start, {5, 2, 0}));
  EXPECT_FALSE(provablyUnreachable(*world, s.start, {2, 3, 0}));
  PlanQuery q;
  q.start = s.start;
  q.timeout_s = 30;  // "no path" must come from the proof, not the clock
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = Planner(world, nullptr).planWithPrior(q, straightPrior(4.0));
  EXPECT_EQ(r.status, PlanStatus::kNoPath) << toString(r.status) << ": " << r.error;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  // The bundled obstacle is no enclosure: its far side is reachable.
  EXPECT_FALSE(provablyUnreachable(*oneObstacleWorld(), oneObstacle().start, {oneObstacle().start.x + 5, 4, 0}));
}

TEST(Reliability, BytesThatAreNotUtf8AreReplacedAndTheJsonIsWritten) {
  PlanQuery q;
  q.command = "move \xff\xfe forward";
  q.start = oneObstacle().start;
  const PlanResult r = Planner(oneObstacleWorld(), nullptr).plan(q);  // no model: bad model, but answered
  EXPECT_EQ(r.status, PlanStatus::kBadModel);
  EXPECT_EQ(core::invalidUtf8Bytes(r.command), 0u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("not UTF-8"), std::string::npos);
  std::string line;
  EXPECT_NO_THROW(line = dumpLine(toJson(r)));
  EXPECT_NE(line.find("\"warnings\""), std::string::npos);
  PlanResult raw;  // a writer handed raw bytes directly still does not throw
  raw.command = "\xc3";
  raw.error = "\xff";
  EXPECT_NO_THROW(dumpLine(toJson(raw)));
}

TEST(Reliability, ACommandOverTheLimitIsABadRequestNamingIt) {
  PlanQuery q;
  q.command = std::string(5000, 'a');
  const PlanResult r = Planner(oneObstacleWorld(), nullptr).plan(q);
  EXPECT_EQ(r.status, PlanStatus::kBadRequest);
  EXPECT_NE(r.error.find("command"), std::string::npos) << r.error;
}

TEST(Reliability, DeadlineCutHasItsNameAndJson) {
  EXPECT_EQ(toString(PlanStatus::kDeadlineCut), "deadline cut");
  PlanResult r;
  r.status = PlanStatus::kDeadlineCut;
  r.path = {{0, 0, 0}, {1, 0, 0}};
  r.min_clearance = 0.3;
  const auto j = toJson(r, 12.5);
  EXPECT_EQ(j["status"], "deadline cut");
  EXPECT_EQ(j["min_clearance_m"], 0.3);
  EXPECT_EQ(j["timing_ms"]["map"], 12.5);
  EXPECT_TRUE(j.contains("error"));
}

}  // namespace
}  // namespace s2t::planning
