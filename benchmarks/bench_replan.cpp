// One re-plan while driving, end to end, as guided sessions make it
// (guidance/execution.h): the rest of the directive's DLM prior re-anchored at
// the robot's estimated pose (planning/reanchor.h) and planned by the
// configured planner (Planner::planWithPrior: the free-prior check, else OMPL
// and the Ipopt projection, then the dense FCL check). Two kinds, the two
// reasons a robot re-plans:
//   strayed:        the robot 10 or 20 cm to either side of its path, at 10 %
//                   to 60 % of it, on the one-obstacle scenario;
//   obstacle ahead: the late-obstacle scenario's hidden box, seen by the
//                   range sensor (maps/range_sensor.h) from the robot at 0.3 m
//                   to 1.5 m along the path, is in the robot's map.
// The prior is the DLM's own for "move forward five meters" from the
// scenario's start (the model samples once; a re-plan never samples it).
// Prints the median, p95 and the share of re-plans that needed Ipopt, per
// kind, then where the time went (OMPL, Ipopt, the FCL check: medians over the
// re-plans that needed Ipopt), with the command line and the machine. The
// projection is the robot's, a differential drive (dlm-scenario's default),
// unless --kinematics holonomic; --projection dense solves the dense-pose problem
// instead of the knots, to compare.
//
// Run: build/benchmarks/bench_replan [--model models/dlm.model] [--repeat 3]
//        [--kinematics differential|holonomic] [--projection knots|dense]

#include <ompl/util/Console.h>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "maps/range_sensor.h"
#include "maps/scenario.h"
#include "planning/planner.h"
#include "planning/reanchor.h"

namespace {

using namespace s2t;

struct Sample {
  double ms = 0;
  double ompl_ms = 0, ipopt_ms = 0, verify_ms = 0;
  int iterations = 0;
  bool projected = false;
  bool seeded = false;
  bool fell_back = false;  ///< the answer is OMPL's path: no projection passed the check
  bool ok = false;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

void report(const char* kind, const std::vector<Sample>& samples) {
  std::vector<double> ms;
  int projected = 0, ok = 0;
  for (const Sample& s : samples) ms.push_back(s.ms), projected += s.projected, ok += s.ok;
  std::printf("| %s | %zu | %.1f | %.1f | %d | %d |\n", kind, samples.size(), quantile(ms, 0.5), quantile(ms, 0.95),
              projected, ok);
}

// Medians of the stages over the re-plans that ran Ipopt.
void reportStages(const char* kind, const std::vector<Sample>& samples) {
  std::vector<double> ompl, ipopt, verify, iterations;
  int seeded = 0, fell_back = 0;
  for (const Sample& s : samples)
    if (s.projected)
      ompl.push_back(s.ompl_ms), ipopt.push_back(s.ipopt_ms), verify.push_back(s.verify_ms),
          iterations.push_back(s.iterations), seeded += s.seeded, fell_back += s.fell_back;
  std::printf("| %s | %zu | %d | %d | %.1f | %.1f | %.1f | %.0f |\n", kind, ompl.size(), seeded, fell_back,
              quantile(ompl, 0.5), quantile(ipopt, 0.5), quantile(verify, 0.5), quantile(iterations, 0.5));
}

Sample replan(const planning::Planner& planner, const planning::PlanResult& plan, const geometry::Pose2& at,
              std::uint64_t seed) {
  planning::PlanQuery q;
  q.command = plan.command;
  q.start = at;
  q.timeout_s = 10;
  q.seed = seed;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t progress = 0;
  const planning::PlanResult r = planner.planWithPrior(q, planning::reanchorPrior(plan, at, progress));
  Sample s;
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.ompl_ms = r.timings.planning_ms;
  s.ipopt_ms = r.timings.optimization_ms;
  s.verify_ms = r.timings.verification_ms;
  s.iterations = r.optimizer_iterations;
  s.projected = !r.prior_was_free;
  s.seeded = r.seeded;
  s.fell_back = r.ok() && !r.prior_was_free && !r.projected;
  s.ok = r.ok();
  return s;
}

geometry::Pose2 along(const geometry::Path2& path, double fraction, double sideways) {
  const geometry::Pose2& p = path[std::min(path.size() - 1, static_cast<std::size_t>(fraction * (path.size() - 1)))];
  return {p.x - sideways * std::sin(p.theta), p.y + sideways * std::cos(p.theta), p.theta};
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path = dlm::model::kDefaultModelFile, command_line;
  int repeat = 3;
  planning::PlannerOptions options;
  options.projection.kinematics = constraints::Kinematics::kDifferentialDrive;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i], v = i + 1 < argc ? argv[i + 1] : "";
    if (a == "--model" && !v.empty())
      model_path = v;
    else if (a == "--repeat" && !v.empty())
      repeat = std::max(1, std::atoi(v.c_str()));
    else if (a == "--kinematics" && (v == "differential" || v == "holonomic"))
      options.projection.kinematics =
          v == "holonomic" ? constraints::Kinematics::kHolonomic : constraints::Kinematics::kDifferentialDrive;
    else if (a == "--projection" && (v == "knots" || v == "dense"))
      options.projection.variables =
          v == "dense" ? constraints::ProjectionVariables::kDensePoses : constraints::ProjectionVariables::kKnots;
    else {
      std::fprintf(stderr,
                   "usage: bench_replan [--model FILE] [--repeat N] [--kinematics differential|holonomic] "
                   "[--projection knots|dense]\n");
      return 2;
    }
  }
  dlm::model::configureThreads(0);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  utsname u{};
  uname(&u);
  std::printf("command: %s\nmachine: %s %s %s %s\n\n", command_line.c_str(), u.nodename, u.sysname, u.release,
              u.machine);
  std::shared_ptr<const dlm::model::DirectiveModel> model;
  try {
    model = dlm::model::DirectiveModel::load(model_path);
  } catch (const std::exception& e) {
    // Run from the repository root, or name the model with --model.
    std::fprintf(stderr, "bench_replan: %s\n", e.what());
    return 1;
  }
  const std::string dir = std::string(S2T_SOURCE_DIR) + "/scenarios/";

  // Strayed: the one-obstacle scenario, the whole map known.
  std::vector<Sample> strayed;
  {
    const maps::Scenario s = maps::loadScenario(dir + "single_target_one_obstacle.json");
    const planning::Planner planner(planning::World::fromScenario(s), model, options);
    planning::PlanQuery q;
    q.command = "move forward five meters";
    q.start = s.start;
    q.timeout_s = 10;
    q.seed = 1;
    const planning::PlanResult plan = planner.plan(q);
    if (!plan.ok()) return std::fprintf(stderr, "bench_replan: the first plan failed\n"), 1;
    for (int r = 0; r < repeat; ++r)
      for (double f : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6})
        for (double side : {-0.2, -0.1, 0.1, 0.2})
          strayed.push_back(replan(planner, plan, along(plan.path, f, side), r));
  }
  // Obstacle ahead: the late-obstacle scenario, the box scanned into the robot's map.
  std::vector<Sample> ahead;
  {
    const maps::Scenario s = maps::loadScenario(dir + "single_target_late_obstacle.json");
    const auto truth = planning::World::fromScenario(s);
    const std::shared_ptr<octomap::OcTree> map = maps::buildOcTree(s, maps::ObstacleSet::kKnownAtStart);
    const planning::Planner blind(planning::World::fromOcTree(map, s.robot, s.area), model, options);
    planning::PlanQuery q;
    q.command = "move forward five meters";
    q.start = s.start;
    q.timeout_s = 10;
    q.seed = 1;
    const planning::PlanResult plan = blind.plan(q);
    if (!plan.ok()) return std::fprintf(stderr, "bench_replan: the first plan failed\n"), 1;
    for (int r = 0; r < repeat; ++r)
      for (double d : {0.3, 0.6, 0.9, 1.2, 1.5}) {
        const geometry::Pose2 at = along(plan.path, d / geometry::pathLength(plan.path), 0.0);
        octomap::OcTree seen(*map);
        maps::integrateScan(seen, maps::scanOcTree(*truth->tree(), at, s.robot), 4.0, 0.3);
        const planning::Planner planner(
            planning::World::fromOcTree(std::make_shared<const octomap::OcTree>(seen), s.robot, s.area), model,
            options);
        ahead.push_back(replan(planner, plan, at, r));
      }
  }
  std::printf("| re-plan | count | median ms | p95 ms | needed Ipopt | ok |\n|---|---:|---:|---:|---:|---:|\n");
  report("strayed (one obstacle, 10-20 cm off the path)", strayed);
  report("obstacle ahead (late obstacle, box just seen)", ahead);
  std::vector<Sample> all = strayed;
  all.insert(all.end(), ahead.begin(), ahead.end());
  report("all", all);
  std::printf(
      "\n| re-plan | needed Ipopt | started from the path driven | OMPL's path kept | OMPL median ms | Ipopt median ms "
      "| FCL check median ms | Ipopt iterations "
      "median |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  reportStages("strayed", strayed);
  reportStages("obstacle ahead", ahead);
  reportStages("all", all);
  return 0;
}
