#pragma once
// One bench_planner case benchmarked by OMPL's own ompl::tools::Benchmark and
// saved in OMPL's log format, the one ompl_benchmark_statistics.py turns into
// the SQLite database that Planner Arena reads.
//
// Contract: on one SimpleSetup over planning::makeSpaceInformation(world),
// from `start` to `goal` (goal tolerance 1e-6, as the bench's baselines), with
// an optimisation objective that any path satisfies (so RRT* and PRM* stop at
// their first solution, as the bench's baselines do), OMPL's Benchmark runs
// the DLM planner (planning::DlmPlanner with `options`), RRTConnect, RRT* and
// PRM*, `runs` times each and at most `timeout_s` seconds a run, then writes
// the log to `file`. No simplification: the bench smooths by projection, not
// with OMPL's simplifier, so the log's times are those of a first solution.
//
// Timing: Benchmark's "time REAL" is solve() alone. The DLM planner's prior
// is sampled before each of its runs (Benchmark's pre-run event calls
// `sample_prior`), so "time REAL" leaves the DLM's sampling out; the run's
// "dlm sampling time REAL" holds it (seconds, like "time REAL"), and their sum
// is the DLM planner's time from words to a path. The DLM planner's runs also
// say where solve() went: "dlm ompl time REAL", "dlm ipopt time REAL",
// "dlm verify time REAL", "dlm prior was free BOOLEAN", "dlm projected
// BOOLEAN", "dlm ipopt iterations INTEGER", and "dlm deadline cut BOOLEAN"
// (the time limit stopped the projection: the path is verified but is not
// the one the run gets with time to finish).
//
// Seeds: ompl::RNG's seed generator is restarted at seed 1 (the bench's
// seed) before the experiment, so a case's log does not depend on what ran
// before it, and the DLM planner's run k uses the prior sampler seed of the
// bench's query seed k (Planner::plan's k * 7919 + 17). Reproducible where
// OMPL allows: times vary; PRM* grows its roadmap in a second thread, so its
// paths vary too; and a run that reaches the time limit is cut by the clock.
//
// Errors: false when OMPL recorded no data or the file cannot be written;
// nothing is written anywhere else (the caller reports the failure).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "planning/planner_options.h"
#include "planning/world.h"

namespace s2t::bench {

/// A DLM prior in the world frame, start first (DlmPlanner::setPrior's arguments).
struct DlmPrior {
  geometry::Path2 consensus;
  std::vector<geometry::Path2> samples;
  std::vector<double> spread;  ///< per consensus pose, m; empty: the tube's width everywhere
};

struct OmplLogProblem {
  /// The experiment's name. One word: ompl_benchmark_statistics.py keeps only the last word of it.
  std::string name;
  std::shared_ptr<const planning::World> world;
  geometry::Pose2 start, goal;
  planning::PlannerOptions options;        ///< the DLM planner's; its sampler seed is set per run
  std::function<DlmPrior()> sample_prior;  ///< the DLM's sampling of the command: the same prior every call
  int dlm_samples = 16;                    ///< K, an experiment property of the log
  int ddim_steps = 10;                     ///< an experiment property of the log
};

/// Runs OMPL's Benchmark on `problem` (see the contract above) and writes its log to `file`.
bool writeOmplLog(const OmplLogProblem& problem, int runs, double timeout_s, const std::string& file);

}  // namespace s2t::bench
