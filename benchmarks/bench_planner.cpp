// The DLM planner against OMPL's RRTConnect, RRT* and PRM* with uniform
// sampling, side by side in one run on the five bundled scenarios.
//
// Each scenario gets one command per target, from the start to the target
// ("move forward 5 meters", "turn left 37 degrees then move forward 3.6
// meters", or the implicit "I am on your left, 3 meters away"), and "move
// forward 4 meters"; each command's reference
// human demonstration is a test driver's demonstration of that directive.
// The DLM planner plans the command end to end (plan()). The baselines plan to
// the same goal (the DLM planner's, adjusted or not) with uniform sampling,
// stop at their first solution, and get the same Ipopt smoothing (the
// projection with their own path as the reference) and the same FCL check.
// Reported per scenario and planner: success, time to a valid path (median,
// p95; the DLM's includes sampling the model), stray of the final path from
// the DLM prior and from the human demonstration (RMSE of positions at equal
// arc-length fractions, m), and the latency breakdown (medians); after the table, the DLM
// planner's end-to-end and projection times over all its plans (median, p95) and its time over
// RRTConnect's per scenario.
// With --compare-projection, each DLM plan is also planned with the original
// dense-pose Ipopt problem (ProjectionVariables::kDensePoses) in the same run,
// as the planner row "DLM planner (dense NLP)", and a table compares the two
// projections (Ipopt time median / p95, iterations, variables, stray).
// With --ompl-log DIR, each command is also run through OMPL's own
// tools::Benchmark after the tables (ompl_log.h), one log per command in the
// format Planner Arena reads; the tables are the same with or without it.
//
// With --prior-baseline FILE (repeatable), each command is also planned by the same DLM planner
// with a baseline's answer as its prior (dlm/training/baseline.h, issue 18), as the planner row
// "DLM planner, <kind> prior": the comparison of the models reaches the planner; its stray from
// the prior is from that baseline's consensus.
//
// Run: build/benchmarks/bench_planner [--model models/dlm.model] [--runs 10] [--png-dir DIR]
//      [--scenario NAME] [--ompl-log DIR] [--compare-projection] [--prior-baseline FILE]...
//      (--help says what each option does)

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "benchmarks/ompl_log.h"
#include "constraints/trajectory_projection.h"
#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/driver.h"
#include "dlm/training/baseline.h"
#include "maps/scenario.h"
#include "planning/dlm_planner.h"
#include "planning/planner.h"
#include "planning/se2.h"
#include "render/map_picture.h"

namespace {

using namespace s2t;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Case {
  std::string scenario;
  std::string command;
  dlm::synthetic::Directive directive;
};

std::string number(double v, int decimals) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

// A command from the start to a target, and the directive it means.
Case caseFor(const maps::Scenario& s, const Eigen::Vector2d& target) {
  const geometry::Pose2 local = geometry::relative(s.start, {target.x(), target.y(), 0.0});
  const double d = std::round(std::hypot(local.x, local.y) * 10) / 10;
  const double deg = std::round(std::atan2(local.y, local.x) * 180 / M_PI);
  Case c{s.name, "", {}};
  if (s.trial == "single_target_implicit" && std::abs(std::abs(deg) - 90) < 1) {
    c.command = std::string("I am on your ") + (deg > 0 ? "left" : "right") + ", " + number(d, 1) + " meters away";
    c.directive = dlm::synthetic::Directive(dlm::synthetic::Step::goal(d, deg * M_PI / 180));
  } else if (std::abs(deg) < 2) {
    c.command = "move forward " + number(d, 1) + " meters";
    c.directive = dlm::synthetic::Directive(dlm::synthetic::Step::forward(d));
  } else {
    c.command = std::string("turn ") + (deg > 0 ? "left " : "right ") + number(std::abs(deg), 0) +
                " degrees then move forward " + number(d, 1) + " meters";
    c.directive = dlm::synthetic::Directive(std::vector<dlm::synthetic::Step>{
        dlm::synthetic::Step::turn(deg * M_PI / 180), dlm::synthetic::Step::forward(d)});
  }
  return c;
}

// Positions at m equal arc-length fractions.
std::vector<Eigen::Vector2d> resample(const geometry::Path2& path, int m) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + geometry::distance(path[i - 1], path[i]);
  std::vector<Eigen::Vector2d> out;
  std::size_t j = 0;
  for (int k = 0; k < m; ++k) {
    const double at = s.back() * k / (m - 1);
    while (j + 2 < path.size() && s[j + 1] < at) ++j;
    const double span = j + 1 < path.size() ? s[j + 1] - s[j] : 0.0;
    const double t = span > 0 ? std::clamp((at - s[j]) / span, 0.0, 1.0) : 0.0;
    const geometry::Pose2 p = j + 1 < path.size() ? geometry::interpolate(path[j], path[j + 1], t) : path[j];
    out.emplace_back(p.x, p.y);
  }
  return out;
}

double rmse(const geometry::Path2& a, const geometry::Path2& b) {
  if (a.empty() || b.empty()) return NAN;
  const auto pa = resample(a, 200), pb = resample(b, 200);
  double sum = 0;
  for (int k = 0; k < 200; ++k) sum += (pa[k] - pb[k]).squaredNorm();
  return std::sqrt(sum / 200);
}

struct Run {
  bool success = false;
  double time_ms = 0, dlm_ms = 0, ompl_ms = 0, ipopt_ms = 0, verify_ms = 0;
  double stray_prior = NAN, stray_demo = NAN;
  int iterations = 0;      // Ipopt's, all margin levels
  bool projected = false;  // Ipopt ran (the prior was not free as it was)
  geometry::Path2 path;    // the verified final path, empty on failure
};

// A uniform-sampling baseline to `goal`, first solution, then the same Ipopt
// smoothing and FCL verification.
Run baseline(const std::string& name, const std::shared_ptr<const planning::World>& world, const geometry::Pose2& start,
             const geometry::Pose2& goal, double timeout) {
  Run run;
  const ob::SpaceInformationPtr si = planning::makeSpaceInformation(world);
  og::SimpleSetup ss(si);
  ss.setStartAndGoalStates(planning::stateOf(si->getStateSpace(), start), planning::stateOf(si->getStateSpace(), goal),
                           1e-6);
  ob::PlannerPtr planner;
  if (name == "RRTConnect") planner = std::make_shared<og::RRTConnect>(si);
  if (name == "RRT*") planner = std::make_shared<og::RRTstar>(si);
  if (name == "PRM*") planner = std::make_shared<og::PRMstar>(si);
  ss.setPlanner(planner);
  // Any path satisfies this objective, so RRT* and PRM* stop at their first
  // solution instead of refining it until the time limit: time to a valid path.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  ss.setup();
  const auto t0 = Clock::now();
  const ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(timeout));
  run.ompl_ms = msSince(t0);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    run.time_ms = run.ompl_ms;
    return run;
  }
  const geometry::Path2 path = planning::toPath(ss.getSolutionPath().getStates(), start.theta);
  const constraints::TrajectoryProjection projection(world->clearance());
  const geometry::Path2 reference = geometry::densify(path, 0.05, world->robot().boundingRadius());
  constraints::ProjectionOptions o;
  o.bounds = world->area();
  o.margin = std::max(o.margin, world->resolution());
  auto t1 = Clock::now();
  const constraints::ProjectionResult r = projection.project(reference, path, o);
  run.ipopt_ms = msSince(t1);
  t1 = Clock::now();
  geometry::Path2 final_path = path;
  if (r.ok() && world->checker().checkPath(r.path).collision_free) final_path = r.path;
  run.success = world->checker().checkPath(final_path).collision_free;
  run.verify_ms = msSince(t1);
  run.time_ms = run.ompl_ms + run.ipopt_ms + run.verify_ms;
  if (run.success) run.path = final_path;
  return run;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double percentile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * v.size())) - 1)];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (!std::isnan(x)) s += x, ++n;
  return n ? s / n : NAN;
}

void writePng(const maps::Scenario& s, const planning::PlanResult& r,
              const std::vector<std::pair<std::string, geometry::Path2>>& others, const geometry::Path2& demo,
              const std::string& file) {
  render::MapPicture pic = render::pictureOf(s);
  pic.title = s.name + ": \"" + r.command + "\"";
  for (const auto& sample : r.samples) pic.paths.push_back({sample, "DLM samples", render::PathStyle::kFaint, {}, ""});
  pic.paths.push_back({demo, "human demonstration", render::PathStyle::kNormal, render::Color{0.2, 0.6, 0.2}, ""});
  pic.paths.push_back({r.prior, "DLM prior", render::PathStyle::kNormal, {}, ""});
  for (const auto& [name, path] : others)
    if (!path.empty()) pic.paths.push_back({path, name, render::PathStyle::kNormal, render::Color{0.8, 0.5, 0.1}, ""});
  if (!r.path.empty()) pic.paths.push_back({r.path, "DLM planner", render::PathStyle::kBold, {}, ""});
  render::writePng(pic, file);
}

const char* const kUsage =
    "usage: bench_planner [--model FILE] [--runs N] [--sample-threads N] [--scenarios DIR] [--scenario NAME] "
    "[--timeout S]\n"
    "                     [--png-dir DIR] [--ompl-log DIR] [--compare-projection]\n"
    "  --model FILE     the DLM model (default: models/dlm.model)\n"
    "  --runs N         seeds per command (default: 10)\n"
    "  --sample-threads N  the DLM's K samples split over N threads (PlannerOptions::sample_threads;\n"
    "                   default 2 on a machine of two cores or more)\n"
    "  --scenarios DIR  the folder of scenario files (default: the bundled scenarios/)\n"
    "  --scenario NAME  only the scenario of that name, e.g. single_target_one_obstacle\n"
    "  --timeout S      each plan's time limit, seconds (default: 2)\n"
    "  --png-dir DIR    a picture of each command's first run\n"
    "  --compare-projection  also plan each DLM command with the original dense-pose Ipopt problem\n"
    "                   (the planner row \"DLM planner (dense NLP)\") and compare the two projections\n"
    "  --prior-baseline FILE  also plan each command with this baseline's answer as the prior\n"
    "                   (dlm-baseline's file; repeatable): the row \"DLM planner, <kind> prior\"\n"
    "  --ompl-log DIR   after the tables, run OMPL's tools::Benchmark (the DLM planner, RRTConnect,\n"
    "                   RRT*, PRM*; --runs runs of at most --timeout s each) on each command and write\n"
    "                   DIR/<scenario>_<case>.log, OMPL's log format: ompl_benchmark_statistics.py\n"
    "                   turns it into the database Planner Arena reads. Its \"time\" is solve() only;\n"
    "                   the DLM's sampling is the DLM planner's \"dlm sampling time\".\n";

// The DLM's samples of `command` in the world frame at `start`, as
// Planner::planWithPrior puts them: the start first, then the robot-frame
// poses composed onto it, headings continuous; the spread gets a 0 for the
// start, where the samples do not spread.
bench::DlmPrior worldPrior(const dlm::model::DirectiveModel& model, const std::string& command,
                           const geometry::Pose2& start, int samples, int ddim_steps, int threads) {
  dlm::model::SampleOptions so;
  so.samples = samples;
  so.threads = threads;
  so.seed = 0;
  so.ddim_steps = ddim_steps;
  const dlm::model::MotionSamples m = model.sample(command, so);
  const auto toWorld = [&](const geometry::Path2& local) {
    geometry::Path2 out{start};
    for (const auto& p : geometry::compose(start, local)) out.push_back(p);
    return geometry::unwrapHeadings(out);
  };
  bench::DlmPrior prior{toWorld(m.consensus), {}, {}};
  for (const auto& s : m.samples) prior.samples.push_back(toWorld(s));
  if (!m.spread.empty()) {
    prior.spread.push_back(0.0);
    prior.spread.insert(prior.spread.end(), m.spread.begin(), m.spread.end());
  }
  return prior;
}

// The OMPL benchmark of one command: the goal its seed-0 plan went to (the
// baselines' goal), the prior of seed 0 in every run.
bench::OmplLogProblem omplLogProblem(const std::string& name, const std::shared_ptr<const planning::World>& world,
                                     const planning::Planner& planner, const planning::PlanQuery& query,
                                     const planning::PlanResult& first) {
  bench::OmplLogProblem p;
  p.name = name;
  p.world = world;
  p.start = query.start;
  p.goal = first.goal;
  p.options = planner.options();
  p.dlm_samples = query.samples;
  p.ddim_steps = planner.options().ddim_steps;
  p.sample_prior = [model = planner.model(), command = query.command, start = query.start, k = query.samples,
                    steps = p.ddim_steps, threads = p.options.sample_threads] {
    return worldPrior(*model, command, start, k, steps, threads);
  };
  if (p.sample_prior().consensus != first.prior)
    std::cerr << "bench_planner: " << name
              << ": the OMPL log's prior is not the plan's (has Planner's frame changed?)\n";
  return p;
}

// False when a log could not be written.
bool writeOmplLogs(const std::vector<bench::OmplLogProblem>& problems, const std::string& dir, int runs,
                   double timeout) {
  std::cout << "\nOMPL benchmark logs (tools::Benchmark, " << runs << " runs per planner, at most " << timeout
            << " s each; \"time\" is solve() only, the DLM's sampling is \"dlm sampling time\"):\n";
  bool all = true;
  for (const bench::OmplLogProblem& p : problems) {
    const std::string file = dir + "/" + p.name + ".log";
    if (!bench::writeOmplLog(p, runs, timeout, file)) {
      std::cerr << "bench_planner: cannot write the OMPL log " << file << "\n";
      all = false;
      continue;
    }
    std::cout << "  OMPL log: " << file << " (" << std::filesystem::file_size(file) << " bytes)\n";
  }
  return all;
}

// A baseline's answer to `command` as the planner's robot-frame prior (what plan() makes of the
// DLM's MotionSamples); empty samples when the baseline refused the command.
planning::RobotFramePrior baselinePrior(const dlm::training::Baseline& baseline, const std::string& command,
                                        int samples, std::uint64_t seed) {
  dlm::model::SampleOptions so;
  so.samples = samples;
  so.seed = seed;
  const dlm::model::MotionSamples m = baseline.sample(command, so);
  if (!m.ok()) return {};
  std::vector<planning::PlanPart> parts;
  for (const dlm::model::MotionPart& p : m.parts) parts.push_back({p.standardized, p.final_pose});
  return {m.samples, m.consensus, m.spread, m.standardized, m.ignored_words, m.mapped_words, parts};
}

}  // namespace

int main(int argc, char** argv) {
  dlm::model::configureThreads(0);  // a setenv here would come after OpenBLAS read it
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  std::string model_path = dlm::model::kDefaultModelFile, scenario_dir = std::string(S2T_SOURCE_DIR) + "/scenarios",
              png_dir, only_scenario, ompl_log_dir;
  int runs = 10, sample_threads = planning::defaultSampleThreads();
  double timeout = 2.0;
  bool compare_projection = false;
  std::vector<std::string> prior_baseline_files;
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (flag == "--compare-projection") {  // a switch: no value
      compare_projection = true;
      --i;
      continue;
    }
    if (i + 1 == argc) {
      std::cerr << "bench_planner: " << flag << " needs a value\n" << kUsage;
      return 2;
    }
    const std::string value = argv[i + 1];
    if (flag == "--model")
      model_path = value;
    else if (flag == "--runs")
      runs = std::max(1, std::atoi(value.c_str()));
    else if (flag == "--sample-threads")
      sample_threads = std::max(1, std::atoi(value.c_str()));
    else if (flag == "--scenarios")
      scenario_dir = value;
    else if (flag == "--timeout")
      timeout = std::atof(value.c_str());
    else if (flag == "--png-dir")
      png_dir = value;
    else if (flag == "--scenario")
      only_scenario = value;
    else if (flag == "--ompl-log")
      ompl_log_dir = value;
    else if (flag == "--prior-baseline")
      prior_baseline_files.push_back(value);
    else {
      std::cerr << kUsage;
      return 2;
    }
  }
  std::error_code no_dir;
  if (!ompl_log_dir.empty() && !std::filesystem::is_directory(ompl_log_dir) &&
      !std::filesystem::create_directories(ompl_log_dir, no_dir)) {  // before the tables' minutes, not after
    std::cerr << "bench_planner: cannot make the folder " << ompl_log_dir << ": " << no_dir.message() << "\n";
    return 2;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(1);
  utsname u{};
  uname(&u);
  std::cout << "command: " << command_line << "\nmachine: " << u.nodename << " " << u.sysname << " " << u.release << " "
            << u.machine << "\nmodel: " << model_path << ", runs per command: " << runs
            << ", DLM sample threads: " << sample_threads << "\n\n";

  std::shared_ptr<const dlm::model::DirectiveModel> model;
  try {
    model = dlm::model::DirectiveModel::load(model_path);
  } catch (const std::exception& e) {
    std::cerr << "bench_planner: " << e.what() << "\n";
    return 1;
  }
  std::vector<std::pair<std::string, std::shared_ptr<const dlm::training::Baseline>>> prior_baselines;
  try {
    for (const std::string& f : prior_baseline_files) {
      std::shared_ptr<const dlm::training::Baseline> b = dlm::training::loadBaseline(f);
      prior_baselines.emplace_back(std::string("DLM planner, ") + dlm::training::baselineName(b->kind()) + " prior", b);
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_planner: " << e.what() << "\n";
    return 1;
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(scenario_dir))
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());

  std::vector<std::string> planners{"DLM planner", "RRTConnect", "RRT*", "PRM*"};
  const std::string dense_name = "DLM planner (dense NLP)";
  if (compare_projection) planners.insert(planners.begin() + 1, dense_name);
  std::vector<std::string> rows = planners;  // the tables' rows: the planners, then the baseline priors
  for (const auto& pb : prior_baselines) rows.push_back(pb.first);
  std::map<std::string, std::map<std::string, std::vector<Run>>> results;  // scenario -> planner -> runs
  std::vector<double> dlm_totals;
  std::vector<bench::OmplLogProblem> ompl_logs;
  bool scenario_found = only_scenario.empty();
  const dlm::synthetic::DriverStyle driver = dlm::synthetic::testDrivers().front();
  for (const std::string& file : files) {
    const maps::Scenario scenario = maps::loadScenario(file);
    if (!only_scenario.empty() && scenario.name != only_scenario) continue;
    scenario_found = true;
    const auto world = planning::World::fromScenario(scenario);
    planning::PlannerOptions options;
    options.sample_threads = sample_threads;
    const planning::Planner planner(world, model, options);
    planning::PlannerOptions dense_options = planner.options();
    dense_options.projection.variables = constraints::ProjectionVariables::kDensePoses;
    const planning::Planner dense_planner(world, model, dense_options);
    // One command per target, and a fixed in-distribution one ("move forward 4
    // meters") that runs into the obstacles of the obstacle scenarios.
    std::vector<Case> cases;
    for (const Eigen::Vector2d& target : scenario.targets) cases.push_back(caseFor(scenario, target));
    cases.push_back(
        {scenario.name, "move forward 4 meters", dlm::synthetic::Directive(dlm::synthetic::Step::forward(4.0))});
    for (const Case& c : cases) {
      geometry::Path2 demo{scenario.start};
      for (const auto& p : geometry::compose(scenario.start, dlm::synthetic::demonstrate(c.directive, driver, 1).poses))
        demo.push_back(p);
      std::cout << scenario.name << ": \"" << c.command << "\"\n";
      const std::string case_name = scenario.name + "_" + std::to_string(&c - cases.data());
      for (int k = 0; k < runs; ++k) {
        planning::PlanQuery query;
        query.command = c.command;
        query.start = scenario.start;
        query.seed = static_cast<std::uint64_t>(k);
        query.timeout_s = timeout;
        const auto runOf = [&](const planning::PlanResult& r) {
          Run d;
          d.success = r.ok();
          d.time_ms = r.timings.total_ms;
          d.dlm_ms = r.timings.dlm_ms;
          d.ompl_ms = r.timings.planning_ms;
          d.ipopt_ms = r.timings.optimization_ms;
          d.verify_ms = r.timings.verification_ms;
          d.iterations = r.optimizer_iterations;
          d.projected = !r.prior_was_free && r.timings.optimization_ms > 0;
          if (r.ok()) {
            d.stray_prior = rmse(r.path, r.prior);
            d.stray_demo = rmse(r.path, demo);
          }
          return d;
        };
        const planning::PlanResult r = planner.plan(query);
        results[scenario.name]["DLM planner"].push_back(runOf(r));
        dlm_totals.push_back(r.timings.total_ms);
        // The same query (same seed) with the dense problem, right after: side by side.
        if (compare_projection) results[scenario.name][dense_name].push_back(runOf(dense_planner.plan(query)));
        for (const auto& [row, b] : prior_baselines) {
          const planning::RobotFramePrior prior = baselinePrior(*b, c.command, query.samples, query.seed);
          results[scenario.name][row].push_back(prior.samples.empty() ? Run{}
                                                                      : runOf(planner.planWithPrior(query, prior)));
        }
        if (r.prior.empty()) continue;
        if (k == 0 && !ompl_log_dir.empty()) ompl_logs.push_back(omplLogProblem(case_name, world, planner, query, r));
        std::vector<std::pair<std::string, geometry::Path2>> others;
        for (std::size_t p = compare_projection ? 2 : 1; p < planners.size(); ++p) {
          Run b = baseline(planners[p], world, scenario.start, r.goal, timeout);
          if (b.success) {
            b.stray_prior = rmse(b.path, r.prior);
            b.stray_demo = rmse(b.path, demo);
          }
          others.emplace_back(planners[p], b.path);
          results[scenario.name][planners[p]].push_back(std::move(b));
        }
        if (k == 0 && !png_dir.empty()) {
          std::filesystem::create_directories(png_dir);
          writePng(scenario, r, others, demo, png_dir + "/" + case_name + ".png");
        }
      }
    }
  }
  if (!scenario_found) {
    std::cerr << "bench_planner: no scenario named " << only_scenario << " in " << scenario_dir << "\n";
    return 2;
  }

  std::cout << "\n| scenario | planner | success | time to valid path median / p95 (ms) | stray from DLM prior (m) | "
               "stray from human demo (m) | DLM / OMPL / Ipopt / verify median (ms) |\n"
               "|---|---|---|---|---|---|---|\n";
  std::map<std::string, std::vector<double>> all_prior, all_demo;
  for (const auto& [scenario, by_planner] : results)
    for (const std::string& name : rows) {
      const auto it = by_planner.find(name);
      if (it == by_planner.end()) continue;
      const std::vector<Run>& rs = it->second;
      std::vector<double> t, dl, om, ip, ve, sp, sd;
      int ok = 0;
      for (const Run& r : rs) {
        ok += r.success;
        if (r.success) t.push_back(r.time_ms);
        dl.push_back(r.dlm_ms), om.push_back(r.ompl_ms), ip.push_back(r.ipopt_ms), ve.push_back(r.verify_ms);
        sp.push_back(r.stray_prior), sd.push_back(r.stray_demo);
        all_prior[name].push_back(r.stray_prior), all_demo[name].push_back(r.stray_demo);
      }
      std::printf("| %s | %s | %d/%zu | %.1f / %.1f | %.3f | %.3f | %.1f / %.1f / %.1f / %.1f |\n", scenario.c_str(),
                  name.c_str(), ok, rs.size(), median(t), percentile(t, 0.95), mean(sp), mean(sd), median(dl),
                  median(om), median(ip), median(ve));
    }
  std::cout << "\nall scenarios, mean stray from the DLM prior (a baseline row: from its own prior) / from the "
               "human demonstration (m):\n";
  for (const std::string& name : rows)
    std::printf("  %-12s %.3f / %.3f\n", name.c_str(), mean(all_prior[name]), mean(all_demo[name]));
  std::printf("DLM planner end to end over %zu plans: median %.1f ms, p95 %.1f ms (issue 15's targets 40 / 80 ms)\n",
              dlm_totals.size(), median(dlm_totals), percentile(dlm_totals, 0.95));
  // Item 2's figure: the projection's time over every DLM plan that ran it (all margin levels).
  std::vector<double> projections;
  for (const auto& [scenario, by_planner] : results)
    if (const auto it = by_planner.find("DLM planner"); it != by_planner.end())
      for (const Run& r : it->second)
        if (r.projected) projections.push_back(r.ipopt_ms);
  if (!projections.empty())
    std::printf(
        "DLM planner's projection (Ipopt) over the %zu plans that ran it: median %.1f ms, p95 %.1f ms "
        "(issue 15's targets 25 / 60 ms)\n",
        projections.size(), median(projections), percentile(projections, 0.95));
  // Item 3's ratio, per scenario, from the same runs as the table.
  const auto times = [](const std::vector<Run>& rs) {
    std::vector<double> t;
    for (const Run& r : rs)
      if (r.success) t.push_back(r.time_ms);
    return t;
  };
  std::cout << "DLM planner / RRTConnect with its smoothing, medians of the time to a valid path (issue 15's "
               "target <= 1.5):";
  for (const auto& [scenario, by_planner] : results) {
    const auto dlm = by_planner.find("DLM planner"), rrt = by_planner.find("RRTConnect");
    if (dlm == by_planner.end() || rrt == by_planner.end()) continue;
    std::printf(" %s %.1f;", scenario.c_str(), median(times(dlm->second)) / median(times(rrt->second)));
  }
  std::cout << "\n";
  if (compare_projection) {
    std::cout << "\nthe projection, knots (the default) against dense poses, plans that ran Ipopt only:\n"
                 "| scenario | projection | success | Ipopt median / p95 (ms) | Ipopt iterations median | stray from "
                 "DLM prior (m) | time to valid path median / p95 (ms) |\n|---|---|---|---|---|---|---|\n";
    for (const auto& [scenario, by_planner] : results)
      for (const std::string& name : {std::string("DLM planner"), dense_name}) {
        const auto it = by_planner.find(name);
        if (it == by_planner.end()) continue;
        std::vector<double> ip, it_count, sp, t;
        int ok = 0, n = 0;
        for (const Run& r : it->second) {
          if (!r.projected) continue;
          ++n, ok += r.success;
          ip.push_back(r.ipopt_ms), it_count.push_back(r.iterations), sp.push_back(r.stray_prior);
          if (r.success) t.push_back(r.time_ms);
        }
        if (n == 0) continue;
        std::printf("| %s | %s | %d/%d | %.1f / %.1f | %.0f | %.3f | %.1f / %.1f |\n", scenario.c_str(),
                    name == dense_name ? "dense poses" : "knots", ok, n, median(ip), percentile(ip, 0.95),
                    median(it_count), mean(sp), median(t), percentile(t, 0.95));
      }
  }
  if (!ompl_log_dir.empty() && !writeOmplLogs(ompl_logs, ompl_log_dir, runs, timeout)) return 1;
  return 0;
}
