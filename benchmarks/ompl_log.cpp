#include "benchmarks/ompl_log.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>

#include <chrono>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "planning/dlm_planner.h"
#include "planning/se2.h"

namespace s2t::bench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;
using Clock = std::chrono::steady_clock;

// Restarts ompl::RNG's seed generator at the bench's seed. OMPL logs an error
// when seeds were already handed out (RNGs made before keep their state), but
// it does reseed the generator (RandomNumbers.cpp, OMPL 1.5.2), and every RNG
// of this experiment is made after this call; the message is muted because it
// reads as a failure.
void restartOmplSeeds() {
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
  ompl::msg::setLogLevel(level);
}

// Debian 12's OMPL is built with an empty OMPL_VERSION (ompl/config.h), so the
// log's first line would read "OMPL version " and ompl_benchmark_statistics.py
// would file the runs under the version "version"; the numeric macros are right.
std::string withVersion(std::string log) {
  const std::string empty = "OMPL version \n";
  if (log.compare(0, empty.size(), empty) == 0)
    log.replace(0, empty.size(),
                "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                    std::to_string(OMPL_PATCH_VERSION) + "\n");
  return log;
}

// Not saveResultsToFile(): where `file` cannot be opened it writes a file
// named after the host and the time into the current directory instead and
// may still answer true.
bool save(const ot::Benchmark& benchmark, const std::string& file) {
  std::ostringstream log;
  if (!benchmark.saveResultsToStream(log)) return false;
  std::ofstream out(file);
  out << withVersion(log.str());
  out.close();
  return !out.fail();
}

// The bench's first-solution objective: any path satisfies it, so RRT* and
// PRM* stop at their first solution instead of refining until the time limit.
ob::OptimizationObjectivePtr firstSolution(const ob::SpaceInformationPtr& si) {
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  return objective;
}

// Sampling happens in the pre-run event, outside Benchmark's clock; the
// post-run event writes its time and the DLM planner's stages into the run.
class DlmRuns {
 public:
  explicit DlmRuns(const OmplLogProblem& problem) : problem_(problem) {}

  void before(const ob::PlannerPtr& planner) {
    auto* dlm = dynamic_cast<planning::DlmPlanner*>(planner.get());
    if (!dlm) return;
    const auto t0 = Clock::now();
    DlmPrior prior = problem_.sample_prior();
    sampling_s_ = std::chrono::duration<double>(Clock::now() - t0).count();
    dlm->setPrior(std::move(prior.consensus), std::move(prior.samples), std::move(prior.spread));
    planning::PlannerOptions o = problem_.options;
    o.sampler.seed = static_cast<std::uint64_t>(run_++) * 7919 + 17;  // Planner::plan's, for query seed run_
    dlm->setOptions(o);
  }

  void after(const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) const {
    const auto* dlm = dynamic_cast<const planning::DlmPlanner*>(planner.get());
    if (!dlm) return;
    const planning::DlmPlannerStats& s = dlm->stats();
    run["dlm sampling time REAL"] = ompl::toString(sampling_s_);
    run["dlm ompl time REAL"] = ompl::toString(s.planning_ms / 1000);
    run["dlm ipopt time REAL"] = ompl::toString(s.optimization_ms / 1000);
    run["dlm verify time REAL"] = ompl::toString(s.verification_ms / 1000);
    run["dlm prior was free BOOLEAN"] = s.prior_was_free ? "1" : "0";
    run["dlm projected BOOLEAN"] = s.projected ? "1" : "0";
    run["dlm deadline cut BOOLEAN"] = s.deadline_cut ? "1" : "0";
    run["dlm ipopt iterations INTEGER"] = std::to_string(s.iterations);
  }

 private:
  const OmplLogProblem& problem_;
  double sampling_s_ = 0;
  int run_ = 0;
};

}  // namespace

bool writeOmplLog(const OmplLogProblem& problem, int runs, double timeout_s, const std::string& file) {
  restartOmplSeeds();
  const ob::SpaceInformationPtr si = planning::makeSpaceInformation(problem.world);
  og::SimpleSetup ss(si);
  ss.setStartAndGoalStates(planning::stateOf(si->getStateSpace(), problem.start),
                           planning::stateOf(si->getStateSpace(), problem.goal), 1e-6);
  ss.setOptimizationObjective(firstSolution(si));
  auto dlm = std::make_shared<planning::DlmPlanner>(si, problem.world, problem.options);
  // SimpleSetup::setup(), which Benchmark calls, would otherwise make a default planner of its own.
  ss.setPlanner(dlm);

  ot::Benchmark benchmark(ss, problem.name);
  benchmark.addPlanner(dlm);
  benchmark.addPlanner(std::make_shared<og::RRTConnect>(si));
  benchmark.addPlanner(std::make_shared<og::RRTstar>(si));
  benchmark.addPlanner(std::make_shared<og::PRMstar>(si));
  benchmark.addExperimentParameter("dlm_samples", "INTEGER", std::to_string(problem.dlm_samples));
  benchmark.addExperimentParameter("dlm_ddim_steps", "INTEGER", std::to_string(problem.ddim_steps));
  DlmRuns dlm_runs(problem);
  benchmark.setPreRunEvent([&](const ob::PlannerPtr& planner) { dlm_runs.before(planner); });
  benchmark.setPostRunEvent(
      [&](const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) { dlm_runs.after(planner, run); });

  // No progress bar (the bench's tables share stdout), no console file in the
  // current directory, no simplification (see the header).
  const ot::Benchmark::Request request(timeout_s, 4096.0, static_cast<unsigned>(runs), 0.05, false, false, false);
  benchmark.benchmark(request);
  return save(benchmark, file);
}

}  // namespace s2t::bench
