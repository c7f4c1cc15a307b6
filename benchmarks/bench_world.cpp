// Throughput of the world queries the planner makes most: FCL footprint
// collision checks and distance-field queries, on a bundled scenario.
// Run: build/benchmarks/bench_world [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>
#include <sys/utsname.h>

#include <random>

#include "constraints/collision_checker.h"
#include "constraints/footprint_clearance.h"
#include "maps/distance_field.h"
#include "maps/scenario.h"

namespace {

using namespace s2t;

const maps::Scenario& scenario() {
  static const maps::Scenario s =
      maps::loadScenario(std::string(S2T_SOURCE_DIR) + "/scenarios/single_target_three_obstacles.json");
  return s;
}

std::vector<geometry::Pose2> randomPoses(std::size_t n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.5, 7.5), a(-M_PI, M_PI);
  std::vector<geometry::Pose2> poses(n);
  for (auto& p : poses) p = {u(rng), u(rng), a(rng)};
  return poses;
}

void BM_FootprintCollisionFcl(benchmark::State& state) {
  const constraints::CollisionChecker checker(maps::buildOcTree(scenario()), scenario().robot);
  const auto poses = randomPoses(4096);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += checker.inCollision(poses[i++ % poses.size()]);
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FootprintCollisionFcl);

void BM_DistanceFieldQuery(benchmark::State& state) {
  const auto tree = maps::buildOcTree(scenario());
  const maps::DistanceField field(
      maps::sliceOcTree(*tree, scenario().robot.groundClearance(), scenario().robot.height(), scenario().area));
  const auto poses = randomPoses(4096);
  std::size_t i = 0;
  double sum = 0;
  Eigen::Vector2d g;
  for (auto _ : state) {
    const auto& p = poses[i++ % poses.size()];
    sum += field.distance({p.x, p.y}, g);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DistanceFieldQuery);

void BM_FootprintClearance(benchmark::State& state) {
  const auto tree = maps::buildOcTree(scenario());
  const constraints::FootprintClearance clearance(
      std::make_shared<maps::DistanceField>(
          maps::sliceOcTree(*tree, scenario().robot.groundClearance(), scenario().robot.height(), scenario().area)),
      scenario().robot);
  const auto poses = randomPoses(4096);
  std::size_t i = 0;
  double sum = 0;
  Eigen::Vector3d g;
  for (auto _ : state) sum += clearance.clearance(poses[i++ % poses.size()], g);
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FootprintClearance);

void BM_BuildOcTreeFromScenario(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(maps::buildOcTree(scenario()));
}
BENCHMARK(BM_BuildOcTreeFromScenario)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  utsname u{};
  uname(&u);
  benchmark::AddCustomContext("command", command);
  benchmark::AddCustomContext("machine", std::string(u.nodename) + " " + u.sysname + " " + u.release + " " + u.machine);
  benchmark::AddCustomContext("scenario", "scenarios/single_target_three_obstacles.json");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
