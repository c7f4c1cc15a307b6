// dlm-scenario: the paper's real-robot trials, closed loop, in simulation. A
// simulated person (a held-out test leader) guides the robot to undisclosed
// targets one command at a time; the planner plugin plans each command; the
// robot drives it; FCL checks what it drove. Prints the paper's table
// (error, directives, time) as Markdown and JSON. A thin shell over guidance/.

#include <ompl/util/Console.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "guidance/report.h"
#include "guidance/session_picture.h"
#include "guidance/trial.h"
#include "maps/scenario.h"
#include "render/map_picture.h"

namespace {

using namespace s2t;
namespace fs = std::filesystem;

constexpr int kExitAllReached = 0, kExitBadInput = 1, kExitUsage = 2, kExitSomeFailed = 3;

std::vector<std::string> bundledScenarios(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// One picture per scenario: "{scenario}" in the name is replaced, else the
// scenario's name is appended to the stem when there are several.
std::string pictureName(const std::string& pattern, const std::string& scenario, bool several) {
  std::string out = pattern;
  const auto at = out.find("{scenario}");
  if (at != std::string::npos) return out.replace(at, 10, scenario);
  if (!several) return out;
  const fs::path p(pattern);
  return (p.parent_path() / (p.stem().string() + "_" + scenario + p.extension().string())).string();
}

void printSession(const guidance::TrialSession& run, int index) {
  const guidance::SessionResult& s = run.result;
  std::cerr << "  session " << index << " (" << run.leader << "): " << (s.success ? "reached" : "NOT reached")
            << (s.collision ? ", COLLISION" : "") << ", error " << s.meanError() << " m, " << s.directives()
            << " directives, " << s.replans << " re-plans, " << s.stops << " stops\n";
  for (const guidance::Leg& l : s.legs) {
    std::cerr << "    \"" << l.command << "\" -> " << planning::toString(l.status) << ", at " << l.end.x << ", "
              << l.end.y << ", clearance " << l.min_clearance << " m\n";
    for (const guidance::Replan& r : l.replans)
      std::cerr << "      re-plan at " << r.time_s << " s (" << r.reason << "): " << planning::toString(r.status)
                << ", " << r.latency_ms << " ms\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OPENBLAS_NUM_THREADS", "1", 0);  // before LibTorch's first call (DESIGN.md)
  CLI::App app{
      "Run the paper's guidance trials in simulation: for each scenario, N sessions with the robot\n"
      "and targets placed at random, a simulated person (held-out test leader) saying one command\n"
      "at a time, the planner planning each, the robot driving it, FCL checking every executed path.\n"
      "Prints a Markdown table (success, collisions, least clearance of the executed paths, re-plans,\n"
      "error m, directives, planning and driving time s) beside the paper's real-robot table.\n\n"
      "The robot drives as a robot by default: a unicycle base at 20 Hz (Go2-sized limits: 1.0 m/s,\n"
      "0.5 m/s reverse, 1.5 rad/s, 1.0 m/s^2, 3 rad/s^2) following each plan with Kanayama's tracking\n"
      "law from a noisy pose estimate, every step checked by FCL, a 360-ray range sensor (4 m) adding\n"
      "obstacles it sees to its map (scenarios with hidden obstacles), and re-planning the rest of the\n"
      "directive from its estimate, with the same DLM prior, when it strays or an obstacle comes near\n"
      "its path. A collision monitor brakes the base before a command would bring its body within\n"
      "--stop-clearance of an obstacle on its map, reading the body's clearance as the sensor sees it\n"
      "and allowing for the drift the base has shown; the robot then re-plans from where it stands.\n"
      "--as-planned puts the robot exactly where each plan says instead (the perfect-tracking\n"
      "table).\n\n"
      "JSON: a list, one object per scenario: scenario, trial, sessions, successes, success_rate,\n"
      "collisions, failed_plans, success_radius_m, mean_error_m, median_error_m, max_error_m,\n"
      "mean_directives, mean_planning_s, mean_driving_s, replans (mean per session),\n"
      "sessions_with_replans, stops (collision-monitor stops, mean per session), median_replan_ms,\n"
      "min_clearance_m, paper_error_m, paper_directives, paper_time_s, model, seed, execution,\n"
      "margin_m, monitor.\n\n"
      "Exit codes: 0 every session reached its targets without collision, 1 bad input (scenario or\n"
      "model), 2 usage, 3 some session failed."};
  std::vector<std::string> scenario_files;
  std::string scenarios_dir = "scenarios", model_path = s2t::dlm::model::kDefaultModelFile, png_path, json_out,
              markdown_out;
  int sessions = 20, png_session = 0, max_directives = 15, samples = 16;
  std::uint64_t seed = 0;
  double radius = 0.5, noise = 0.0, speed = 0.8, actuation = 0.05, heading_noise = 3.0, localization = 0.02,
         localization_heading = 1.0, margin = 0.15;
  bool all = false, verbose = false, as_planned = false, no_replan = false, no_monitor = false;
  double stop_clearance = guidance::CollisionMonitorOptions{}.stop_clearance;
  std::string kinematics = "differential";
  std::string projection = "knots";
  auto* scen = app.add_option("--scenario", scenario_files, "scenario JSON file (repeatable)");
  app.add_flag("--all", all, "every bundled scenario (*.json in --scenarios-dir)")->excludes(scen);
  app.add_option("--scenarios-dir", scenarios_dir, "where --all looks")->capture_default_str();
  app.add_option("--sessions", sessions, "sessions per scenario")->check(CLI::Range(1, 10000))->capture_default_str();
  app.add_option("--seed", seed, "random seed: layouts, leaders, plans")->capture_default_str();
  app.add_option("--model", model_path, "DLM model file")->capture_default_str();
  app.add_option("--png", png_path,
                 "picture of one session per scenario; with several scenarios FILE gets _<scenario> (or "
                 "replaces {scenario})");
  app.add_option("--png-session", png_session, "which session the picture shows (0-based)")->capture_default_str();
  app.add_option("--json", json_out, "write the JSON list to FILE, or - for standard output");
  app.add_option("--markdown", markdown_out, "also write the Markdown table to FILE");
  app.add_option("--radius", radius, "success radius, m (the paper's simulation used 1)")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  app.add_option("--max-directives", max_directives, "the person gives up after this many per target")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_flag("--as-planned", as_planned,
               "the robot is exactly where each plan says (no base, no noise, no re-plans)");
  app.add_option("--tracking-noise", noise, "with --as-planned: drift per metre driven, 1 sigma (0: perfect tracking)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--actuation-noise", actuation, "how far the base strays open loop, m per second of driving (1 sigma)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--heading-noise", heading_noise, "its heading drift, degrees per second of driving (1 sigma)")
      ->check(CLI::Range(0.0, 45.0))
      ->capture_default_str();
  app.add_option("--localization-noise", localization, "error of the pose estimate, m per axis (1 sigma)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--localization-heading-noise", localization_heading,
                 "error of the heading estimate, degrees (1 sigma)")
      ->check(CLI::Range(0.0, 45.0))
      ->capture_default_str();
  app.add_option("--margin", margin, "safety margin every plan keeps from obstacles, m")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--kinematics", kinematics,
                 "what the plans assume the base can do: differential (no sideways motion, as the unicycle "
                 "drives) or holonomic (sideways too; the tracker then turns where a plan steps sideways)")
      ->check(CLI::IsMember({"holonomic", "differential"}))
      ->capture_default_str();
  app.add_option("--projection", projection,
                 "what the Ipopt projection optimises: knots (the default: a pose every 0.25 m, every 0.1 m with "
                 "arcs between them for --kinematics differential) or dense (every 5 cm pose: the original, "
                 "slower problem, to compare)")
      ->check(CLI::IsMember({"knots", "dense"}))
      ->capture_default_str();
  app.add_flag("--no-replan", no_replan,
               "the robot follows each first plan to its end (or into an obstacle, without the monitor)");
  app.add_flag("--no-monitor", no_monitor,
               "no collision monitor: the robot does not brake before a command brings it within "
               "--stop-clearance of an obstacle (it then re-plans from a stand; without re-planning it ends the leg)");
  app.add_option("--stop-clearance", stop_clearance,
                 "m of the robot's map the collision monitor keeps the body from obstacles (braking included)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--speed", speed, "robot speed for the driving time, m/s")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  app.add_option("--samples", samples, "DLM samples K per plan")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_flag("-v,--verbose", verbose, "print every session's commands (standard error)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }
  dlm::model::configureThreads(0);  // one BLAS thread, LibTorch's default (DESIGN.md)

  if (!all && scenario_files.empty()) {
    std::cerr << "dlm-scenario: give --scenario FILE or --all (see --help)\n";
    return kExitUsage;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  std::vector<maps::Scenario> scenarios;
  std::shared_ptr<const dlm::model::DirectiveModel> model;
  try {
    if (all) scenario_files = bundledScenarios(scenarios_dir);
    if (scenario_files.empty()) throw std::runtime_error("no scenario in " + scenarios_dir);
    for (const auto& f : scenario_files) scenarios.push_back(maps::loadScenario(f));
    model = dlm::model::DirectiveModel::load(model_path);
  } catch (const std::exception& e) {
    std::cerr << "dlm-scenario: " << e.what() << "\n";
    return kExitBadInput;
  }

  guidance::TrialOptions options;
  options.sessions = sessions;
  options.seed = seed;
  options.leader.success_radius = radius;
  options.leader.max_directives = max_directives;
  options.session.tracking_noise = noise;
  options.session.speed = speed;
  options.session.samples = samples;
  options.session.plan.safety_margin = margin;
  guidance::ExecutionOptions& x = options.session.execution;
  x.mode = as_planned ? guidance::Execution::kAsPlanned : guidance::Execution::kRobot;
  x.actuation.actuation_m = actuation;
  x.actuation.heading_deg = heading_noise;
  x.localization.position_m = localization;
  x.localization.heading_deg = localization_heading;
  x.replan = !no_replan;
  x.monitor.enabled = !no_monitor;
  x.monitor.stop_clearance = stop_clearance;
  if (kinematics == "differential")
    options.session.plan.projection.kinematics = constraints::Kinematics::kDifferentialDrive;
  if (projection == "dense") options.session.plan.projection.variables = constraints::ProjectionVariables::kDensePoses;

  std::vector<guidance::TrialStats> trials;
  bool all_reached = true;
  for (const maps::Scenario& s : scenarios) {
    std::cerr << "dlm-scenario: " << s.name << ", " << sessions << " sessions...\n";
    trials.push_back(guidance::runTrial(s, model, options));
    const guidance::TrialStats& t = trials.back();
    all_reached = all_reached && t.successes == t.sessions;
    if (verbose)
      for (std::size_t i = 0; i < t.runs.size(); ++i) printSession(t.runs[i], int(i));
    if (!png_path.empty()) {
      const std::size_t k = std::min<std::size_t>(std::size_t(std::max(png_session, 0)), t.runs.size() - 1);
      const guidance::TrialSession& run = t.runs[k];
      char title[256];
      std::snprintf(title, sizeof title, "%s, session %zu (%s): %d directives, error %.2f m%s", s.name.c_str(), k,
                    run.leader.c_str(), run.result.directives(), run.result.meanError(),
                    run.result.collision ? ", COLLISION" : "");
      const std::string file = pictureName(png_path, s.name, scenarios.size() > 1);
      try {
        render::writePng(guidance::pictureOfSession(run.layout, run.result.legs, title), file);
        std::cerr << "dlm-scenario: wrote " << file << "\n";
      } catch (const std::exception& e) {
        std::cerr << "dlm-scenario: " << e.what() << "\n";
        return kExitBadInput;
      }
    }
  }

  const std::string table = guidance::markdownTable(trials);
  (json_out == "-" ? std::cerr : std::cout) << table;
  if (!markdown_out.empty()) std::ofstream(markdown_out) << table;
  if (!json_out.empty()) {
    nlohmann::json list = nlohmann::json::parse(guidance::jsonReport(trials));
    for (auto& o : list) {
      o["model"] = model_path;
      o["seed"] = seed;
      o["execution"] = as_planned ? "as planned" : no_replan ? "robot, no re-planning" : "robot";
      o["margin_m"] = margin;
      o["monitor"] = !as_planned && !no_monitor;
    }
    if (json_out == "-") {
      std::cout << list.dump(2) << "\n";
    } else {
      std::ofstream f(json_out);
      if (!(f << list.dump(2) << "\n")) {
        std::cerr << "dlm-scenario: cannot write " << json_out << "\n";
        return kExitBadInput;
      }
    }
  }
  return all_reached ? kExitAllReached : kExitSomeFailed;
}
