// dlm-plan: a command (typed, or spoken in a WAV file) and a map in, a
// collision-free SE(2) path out, as JSON and/or a PNG. A thin shell over
// planning/planner.h: it loads the map and the model once through their public
// calls (World, DirectiveModel::load), hears a recording with speech/listener.h,
// maps their errors to its statuses and exit codes, configures one Planner and
// plans every command with it.

#include <ompl/util/Console.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "guidance/plan_picture.h"
#include "maps/map_error.h"
#include "maps/occupancy_grid.h"
#include "maps/scenario.h"
#include "planning/batch.h"
#include "planning/plan_json.h"
#include "planning/planner.h"
#include "render/map_picture.h"
#include "speech/listener.h"

namespace {

using namespace s2t;
using nlohmann::json;

constexpr int kExitPath = 0, kExitBadInput = 1, kExitUsage = 2, kExitNotAMotion = 3, kExitNoPath = 4,
              kExitDeadlineCut = 5;

int exitCodeOf(planning::PlanStatus s) {
  switch (s) {
    case planning::PlanStatus::kOk:
    case planning::PlanStatus::kGoalAdjusted:
      return kExitPath;
    case planning::PlanStatus::kNotAMotion:
    case planning::PlanStatus::kNoSpeech:
    case planning::PlanStatus::kAskToRepeat:
    case planning::PlanStatus::kAskWhere:
      return kExitNotAMotion;
    case planning::PlanStatus::kBadMap:
    case planning::PlanStatus::kBadModel:
    case planning::PlanStatus::kBadRequest:
    case planning::PlanStatus::kBadAudio:
      return kExitBadInput;
    case planning::PlanStatus::kDeadlineCut:
      return kExitDeadlineCut;
    case planning::PlanStatus::kStartInCollision:
    case planning::PlanStatus::kNoPath:
    case planning::PlanStatus::kTimedOut:
    case planning::PlanStatus::kCancelled:
      return kExitNoPath;
  }
  return kExitNoPath;
}

// The answer for an input dlm-plan could not use (a map, model or start): the
// error's type says which status (a MapError "bad map", a ModelError "bad
// model", anything else `otherwise`); printed as a plan's answer would be.
int badInput(const std::exception& e, planning::PlanStatus otherwise, const std::string& command,
             const geometry::Pose2& start, double margin, const std::string& json_out);

void writePicture(const planning::PlanResult& r, const planning::World* world, const std::string& map_name,
                  const std::string& file) {
  render::writePng(guidance::pictureOfPlan(r, world, map_name), file);
}

// False when the answer could not be written (a full disk, /dev/full, a closed pipe).
bool emit(const json& j, const std::string& json_out, std::ostream* file) {
  std::ostream* out = json_out == "-" ? &std::cout : file;
  if (!out) return true;
  *out << planning::dumpLine(j) << "\n" << std::flush;
  return static_cast<bool>(*out);
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

void printSummary(const planning::PlanResult& r) {
  if (r.transcript && r.transcript->empty())
    std::cout << "heard no words\n";
  else if (r.transcript)
    std::cout << "heard \"" << *r.transcript << "\" (confidence " << r.transcript_confidence.value_or(0.0) << ")\n";
  std::cout << "\"" << r.command << "\" -> " << planning::toString(r.status);
  if (!r.standardized.empty()) std::cout << " (standardized: \"" << r.standardized << "\")";
  if (!r.ignored_words.empty()) std::cout << " (not understood, ignored: " << joined(r.ignored_words) << ")";
  if (!r.mapped_words.empty()) std::cout << " (read by meaning: " << joined(r.mapped_words) << ")";
  std::cout << "\n";
  if (r.parts.size() > 1)
    for (std::size_t i = 0; i < r.parts.size(); ++i)
      std::cout << "  part " << i + 1 << ": \"" << r.parts[i].standardized << "\" ends at (" << r.parts[i].goal.x
                << ", " << r.parts[i].goal.y << ", " << r.parts[i].goal.theta << ")\n";
  if (r.hasPath()) {
    std::cout << "  goal " << r.goal.x << ", " << r.goal.y << ", " << r.goal.theta
              << (r.goal_adjusted ? " (adjusted: the command's goal is not free: an obstacle or the area's edge)" : "")
              << "\n"
              << "  path " << r.path.size() << " poses, " << geometry::pathLength(r.path) << " m, min clearance "
              << r.min_clearance << " m (margin " << r.safety_margin << " m " << (r.margin_met ? "kept" : "not kept")
              << "), " << (r.prior_was_free ? "the DLM prior as it is" : "planned and projected") << "\n";
  }
  if (!r.ok()) std::cout << "  " << r.error << "\n";
  for (const std::string& w : r.warnings) std::cout << "  warning: " << w << "\n";
  std::cout << "  time " << r.timings.total_ms << " ms (DLM " << r.timings.dlm_ms << ", OMPL " << r.timings.planning_ms
            << ", Ipopt " << r.timings.optimization_ms << ", verification " << r.timings.verification_ms << ")\n";
}

int badInput(const std::exception& e, planning::PlanStatus otherwise, const std::string& command,
             const geometry::Pose2& start, double margin, const std::string& json_out) {
  std::cerr << "dlm-plan: " << e.what() << "\n";
  planning::PlanResult r;
  r.command = command;
  r.start = start;
  r.safety_margin = margin;
  r.status = dynamic_cast<const maps::MapError*>(&e)            ? planning::PlanStatus::kBadMap
             : dynamic_cast<const dlm::model::ModelError*>(&e)  ? planning::PlanStatus::kBadModel
             : dynamic_cast<const speech::RecognizerError*>(&e) ? planning::PlanStatus::kBadModel
             : dynamic_cast<const speech::AudioError*>(&e)      ? planning::PlanStatus::kBadAudio
                                                                : otherwise;
  r.error = e.what();
  if (json_out == "-") std::cout << planning::dumpLine(planning::toJson(r)) << "\n";
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OPENBLAS_NUM_THREADS", "1", 0);  // before LibTorch's first call (DESIGN.md)
  CLI::App app{
      "Plan a command (typed with --command, or spoken in a WAV file with --audio) on a map: the\n"
      "speech front end (speexdsp noise suppression and voice activity, PocketSphinx with the\n"
      "domain language model) hears a recording; the DLM samples human-like motions, the planner\n"
      "keeps its consensus when it is collision-free, else plans around the obstacles with OMPL and\n"
      "projects the prior with Ipopt; the path is verified by FCL. Metres and radians.\n\n"
      "JSON (one object per command): status, command, [transcript, transcript_confidence: with\n"
      "--audio], standardized, ignored_words (words not\n"
      "understood and dropped), mapped_words (unknown words read by meaning, \"from -> to\"),\n"
      "parts [{standardized, goal}] (each part of a sequence, sampled on its own words and\n"
      "chained; one for any other command), start, goal, command_goal,\n"
      "goal_adjusted, path [[x, y, theta], ...], prior, samples (count), prior_was_free,\n"
      "optimizer_iterations, min_clearance_m (to the nearest obstacle or the area's edge), safety_margin\n"
      "(m, as asked), margin_met (every pose keeps it, less only near an end that is itself closer; null\n"
      "without a path), timing_ms {dlm, planning, optimization, verification, total, map (loading and\n"
      "building the map, once before the first plan; not part of total)}, warnings [text] (bytes that\n"
      "were not UTF-8, replaced by U+FFFD; a command cut at a limit), and error when not ok. Status: ok,\n"
      "goal adjusted, deadline cut (a verified path the deadline stopped before its projection\n"
      "converged), not a motion, ask where (the command goes to a place it names but does not say how\n"
      "far or which way it is: \"go to the kitchen\", \"come here\"; nothing moves), start in collision,\n"
      "no path, timed out, cancelled, bad map, bad model,\n"
      "bad request (the error names the field: a distance over 12 m, a negative one, 'nan', a command\n"
      "over 1000 bytes, ...); with --audio also bad audio, no speech, ask to repeat (the transcript is\n"
      "less sure than --min-confidence). Limits: docs/RELIABILITY.md.\n\n"
      "Exit codes: 0 a path (ok or goal adjusted; with --batch: every line was answered and written),\n"
      "1 bad input (map, model, audio, start or batch file, a bad request, an answer that could not be\n"
      "written; the message says which), 2 usage, 3 not a motion (or ask where, no speech, ask to\n"
      "repeat), 4 no path (start in collision, no path, timed out, cancelled), 5 deadline cut."};
  std::string command, map_path, scenario_path, start_text, png_path, json_out, batch_path;
  std::string model_path = s2t::dlm::model::kDefaultModelFile, kinematics = "holonomic", audio_path;
  speech::RecognizerConfig recognizer_config;
  double min_confidence = speech::kRecommendedMinConfidence;
  int samples = 16;
  int sample_threads = planning::defaultSampleThreads();
  std::uint64_t seed = 0;
  double timeout = 2.0, margin = planning::PlannerOptions{}.safety_margin;
  auto* command_opt = app.add_option("--command", command, "the command, e.g. \"move forward two meters\"");
  auto* map_opt = app.add_option("--map", map_path, "OctoMap .bt or .ot file (none: free space)");
  app.add_option("--scenario", scenario_path, "scenario JSON file (its map and start)")->excludes(map_opt);
  app.add_option("--start", start_text, "start pose x,y,theta (m, rad; default the scenario's start or 0,0,0)");
  app.add_option("--samples", samples, "DLM samples K")->check(CLI::Range(1, 256));
  app.add_option("--sample-threads", sample_threads,
                 "threads the K samples are split over (the same samples either way; default 2 on two cores or more)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app.add_option("--seed", seed, "random seed: the same seed gives the same path");
  app.add_option("--png", png_path, "write a picture: samples faint, prior, path bold, goal, start");
  app.add_option("--json", json_out, "write the JSON answer to FILE, or - for standard output");
  auto* batch_opt =
      app.add_option("--batch", batch_path, "plan every line of FILE (one command a line; one JSON object a line out)")
          ->excludes(command_opt);
  app.add_option("--audio", audio_path, "plan the command spoken in this WAV file (any PCM or float WAV)")
      ->excludes(command_opt)
      ->excludes(batch_opt);
  app.add_option("--lm", recognizer_config.language_model, "with --audio: the speech language model")
      ->capture_default_str();
  app.add_option("--dict", recognizer_config.dictionary, "with --audio: its pronunciation dictionary")
      ->capture_default_str();
  app.add_option("--min-confidence", min_confidence, "with --audio: ask to repeat under this transcript confidence")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--model", model_path, "DLM model file")->capture_default_str();
  app.add_option("--timeout", timeout, "seconds allowed per plan")
      ->check(CLI::Range(0.01, 600.0))
      ->capture_default_str();
  app.add_option("--margin", margin,
                 "safety margin, m: the clearance the path keeps from every obstacle where it can (less only\n"
                 "near a start or goal that is itself closer; where it cannot, the largest it can, and\n"
                 "margin_met says false)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--kinematics", kinematics, "holonomic (a quadruped) or differential")
      ->check(CLI::IsMember({"holonomic", "differential"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }
  // CLI11's Range lets NaN through (every comparison with it is false).
  if (!std::isfinite(timeout) || !std::isfinite(margin) || !std::isfinite(min_confidence)) {
    std::cerr << "dlm-plan: --timeout, --margin and --min-confidence must be finite numbers\n";
    return kExitUsage;
  }
  dlm::model::configureThreads(0);  // one BLAS thread, LibTorch's default (DESIGN.md)

  if (command.empty() && batch_path.empty() && audio_path.empty()) {
    std::cerr << "dlm-plan: give --command TEXT, --audio FILE.wav or --batch FILE (see --help)\n";
    return kExitUsage;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  planning::PlannerOptions options;
  options.min_transcript_confidence = min_confidence;
  options.safety_margin = margin;
  options.sample_threads = sample_threads;
  if (kinematics == "differential") options.projection.kinematics = constraints::Kinematics::kDifferentialDrive;
  planning::PlanQuery query;
  query.samples = samples;
  query.seed = seed;
  query.timeout_s = timeout;
  std::shared_ptr<const planning::World> world;  // null: free space around the start
  std::string map_name;
  const auto map_started = std::chrono::steady_clock::now();
  try {
    if (!scenario_path.empty()) {
      const maps::Scenario s = maps::loadScenario(scenario_path);
      world = planning::World::fromScenario(s);
      query.start = s.start;
      map_name = s.name;
    } else if (!map_path.empty()) {
      world = planning::World::load(map_path);
      map_name = map_path;
    }
    if (!start_text.empty()) query.start = geometry::parsePose(start_text);
  } catch (const std::exception& e) {
    return badInput(e, planning::PlanStatus::kBadRequest, command, {}, margin, json_out);
  }
  // Building the map is not part of any plan's timing_ms.total: it is reported apart (timing_ms.map).
  const std::optional<double> map_ms =
      world ? std::optional<double>(
                  std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - map_started).count())
            : std::nullopt;
  std::shared_ptr<const dlm::model::DirectiveModel> model;
  try {
    model = dlm::model::DirectiveModel::load(model_path);  // once, also for a batch
  } catch (const std::exception& e) {                      // a ModelError naming the file, or the library below failing
    return badInput(e, planning::PlanStatus::kBadModel, command, query.start, margin, json_out);
  }
  const planning::Planner planner(world, model, options);

  std::ofstream json_file;
  if (!json_out.empty() && json_out != "-") {
    json_file.open(json_out);
    if (!json_file) {
      std::cerr << "dlm-plan: cannot write " << json_out << "\n";
      return kExitBadInput;
    }
  }
  std::ostream* json_stream = json_file.is_open() ? &json_file : nullptr;
  const bool quiet = json_out == "-";

  if (!batch_path.empty()) {
    struct stat info {};
    std::ifstream in;
    if (::stat(batch_path.c_str(), &info) == 0 && !S_ISDIR(info.st_mode)) in.open(batch_path, std::ios::binary);
    if (!in.is_open()) {
      std::cerr << "dlm-plan: cannot read " << batch_path << " (missing, unreadable or a directory)\n";
      return kExitBadInput;
    }
    std::ostream* out = quiet ? &std::cout : json_stream;
    const planning::BatchSummary done = planning::runBatch(
        in, out,
        [&](const std::string& line) {
          planning::PlanQuery q = query;
          q.command = line;
          return planner.plan(q);
        },
        [&](const planning::PlanResult& r) {
          if (!quiet) printSummary(r);
        },
        map_ms);
    if (done.write_error) {
      std::cerr << "dlm-plan: cannot write the answers to " << (quiet ? "standard output" : json_out) << "\n";
      return kExitBadInput;
    }
    if (done.endless_line || done.read_error) {
      std::cerr << "dlm-plan: " << batch_path << ": "
                << (done.endless_line ? "a line with no end (over 1 MiB); the batch stopped there" : "read error")
                << "\n";
      return kExitBadInput;
    }
    return kExitPath;
  }

  query.command = command;
  if (!audio_path.empty()) {
    try {
      // The recording first: the recognizer's models load only for a usable one.
      const speech::Audio audio = speech::readWav(audio_path);
      const speech::Listener listener(std::make_shared<const speech::Recognizer>(recognizer_config));
      const auto heard = listener.hearCommand(audio);
      query.command = heard ? heard->transcript.text : "";
      query.heard = planning::HeardCommand{heard ? heard->transcript.confidence : 0.0};
    } catch (const std::exception& e) {
      return badInput(e, planning::PlanStatus::kBadAudio, "", query.start, margin, json_out);
    }
  }
  const planning::PlanResult r = planner.plan(query);
  if (!emit(planning::toJson(r, map_ms), json_out, json_stream)) {
    std::cerr << "dlm-plan: cannot write the answer to " << (quiet ? "standard output" : json_out) << "\n";
    return kExitBadInput;
  }
  if (!quiet) printSummary(r);
  if (!png_path.empty()) {
    try {
      writePicture(r, world.get(), map_name, png_path);
      if (!quiet) std::cout << "wrote " << png_path << "\n";
    } catch (const std::exception& e) {
      std::cerr << "dlm-plan: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  return exitCodeOf(r.status);
}
