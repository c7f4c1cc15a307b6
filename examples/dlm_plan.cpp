// dlm-plan: a command (typed, or spoken in a WAV file) and a map in, a
// collision-free SE(2) path out, as JSON and/or a PNG. A thin shell over
// planning/planner.h: it loads the map and the model once through their public
// calls (World, DirectiveModel::load), hears a recording with speech/listener.h,
// maps their errors to its statuses and exit codes, configures one Planner and
// plans every command with it.

#include <ompl/util/Console.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "maps/map_error.h"
#include "maps/occupancy_grid.h"
#include "maps/scenario.h"
#include "planning/planner.h"
#include "render/map_picture.h"
#include "speech/listener.h"

namespace {

using namespace s2t;
using nlohmann::json;

constexpr int kExitPath = 0, kExitBadInput = 1, kExitUsage = 2, kExitNotAMotion = 3, kExitNoPath = 4;

int exitCodeOf(planning::PlanStatus s) {
  switch (s) {
    case planning::PlanStatus::kOk:
    case planning::PlanStatus::kGoalAdjusted:
      return kExitPath;
    case planning::PlanStatus::kNotAMotion:
    case planning::PlanStatus::kNoSpeech:
    case planning::PlanStatus::kAskToRepeat:
      return kExitNotAMotion;
    case planning::PlanStatus::kBadMap:
    case planning::PlanStatus::kBadModel:
    case planning::PlanStatus::kBadRequest:
    case planning::PlanStatus::kBadAudio:
      return kExitBadInput;
    default:
      return kExitNoPath;
  }
}

json poseJson(const geometry::Pose2& p) {
  return json::array({p.x, p.y, p.theta});
}

json pathJson(const geometry::Path2& path) {
  json a = json::array();
  for (const auto& p : path) a.push_back(poseJson(p));
  return a;
}

// The answer for an input dlm-plan could not use (a map, model or start): the
// error's type says which status (a MapError "bad map", a ModelError "bad
// model", anything else `otherwise`); printed as a plan's answer would be.
int badInput(const std::exception& e, planning::PlanStatus otherwise, const std::string& command,
             const geometry::Pose2& start, double margin, const std::string& json_out);

json resultJson(const planning::PlanResult& r) {
  json j;
  j["status"] = planning::toString(r.status);
  j["command"] = r.command;
  if (r.transcript) {
    j["transcript"] = *r.transcript;
    j["transcript_confidence"] = r.transcript_confidence ? json(*r.transcript_confidence) : json(nullptr);
  }
  j["standardized"] = r.standardized;
  j["ignored_words"] = r.ignored_words;
  j["mapped_words"] = r.mapped_words;
  j["parts"] = json::array();
  for (const planning::PlanPart& p : r.parts)
    j["parts"].push_back({{"standardized", p.standardized}, {"goal", poseJson(p.goal)}});
  j["start"] = poseJson(r.start);
  j["goal"] = r.prior.empty() ? json(nullptr) : poseJson(r.goal);
  j["command_goal"] = r.prior.empty() ? json(nullptr) : poseJson(r.command_goal);
  j["goal_adjusted"] = r.goal_adjusted;
  j["path"] = pathJson(r.path);
  j["prior"] = pathJson(r.prior);
  j["samples"] = r.samples.size();
  j["prior_was_free"] = r.prior_was_free;
  j["optimizer_iterations"] = r.optimizer_iterations;
  j["min_clearance_m"] = r.ok() ? json(r.min_clearance) : json(nullptr);
  j["safety_margin"] = r.safety_margin;
  j["margin_met"] = r.ok() ? json(r.margin_met) : json(nullptr);
  j["timing_ms"] = {{"dlm", r.timings.dlm_ms},
                    {"planning", r.timings.planning_ms},
                    {"optimization", r.timings.optimization_ms},
                    {"verification", r.timings.verification_ms},
                    {"total", r.timings.total_ms}};
  if (!r.ok()) j["error"] = r.error;
  return j;
}

void writePicture(const planning::PlanResult& r, const planning::World* world, const std::string& map_name,
                  const std::string& file) {
  render::MapPicture pic;
  if (world && world->scenario() && !world->isFreeSpace()) {
    pic = render::pictureOf(*world->scenario());
  } else if (world && !world->isFreeSpace()) {
    pic.robot = world->robot();
    pic.occupancy = maps::sliceOcTree(*world->tree(), pic.robot.groundClearance(), pic.robot.height(), world->area());
    pic.area = world->area();
  }
  pic.title = "\"" + r.command + "\": " + planning::toString(r.status) + (map_name.empty() ? "" : " on " + map_name);
  pic.start = r.start;
  pic.targets.clear();
  if (!r.prior.empty()) pic.targets.push_back({r.goal.x, r.goal.y});
  for (const auto& s : r.samples) pic.paths.push_back({s, "DLM samples", render::PathStyle::kFaint, {}, ""});
  if (!r.prior.empty()) pic.paths.push_back({r.prior, "DLM prior (consensus)", render::PathStyle::kNormal, {}, ""});
  if (!r.path.empty()) pic.paths.push_back({r.path, "planned path", render::PathStyle::kBold, {}, ""});
  if (!world) pic.area = render::areaAround(pic.paths);
  render::writePng(pic, file);
}

void emit(const json& j, const std::string& json_out, std::ostream* file) {
  if (json_out == "-")
    std::cout << j.dump() << "\n" << std::flush;
  else if (file)
    *file << j.dump() << "\n";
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
  if (r.ok()) {
    std::cout << "  goal " << r.goal.x << ", " << r.goal.y << ", " << r.goal.theta
              << (r.goal_adjusted ? " (adjusted: the command's goal is inside an obstacle)" : "") << "\n"
              << "  path " << r.path.size() << " poses, " << geometry::pathLength(r.path) << " m, min clearance "
              << r.min_clearance << " m (margin " << r.safety_margin << " m " << (r.margin_met ? "kept" : "not kept")
              << "), " << (r.prior_was_free ? "the DLM prior as it is" : "planned and projected") << "\n";
  } else {
    std::cout << "  " << r.error << "\n";
  }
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
  if (json_out == "-") std::cout << resultJson(r).dump() << "\n";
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
      "optimizer_iterations, min_clearance_m, safety_margin (m, as asked), margin_met (every pose\n"
      "keeps it, less only near an end that is itself closer; null without a path), timing_ms {dlm,\n"
      "planning, optimization, verification, total}, and error when it failed. Status: ok, goal adjusted, not a "
      "motion, start in collision,\n"
      "no path, timed out, cancelled, bad map, bad model, bad request; with --audio also bad audio,\n"
      "no speech, ask to repeat (the transcript is less sure than --min-confidence).\n\n"
      "Exit codes: 0 a path (ok or goal adjusted; with --batch: every line was answered),\n"
      "1 bad input (map, model, audio, start or batch file; the message says which), 2 usage,\n"
      "3 not a motion (or no speech, or ask to repeat), 4 no path (start in collision, no path,\n"
      "timed out)."};
  std::string command, map_path, scenario_path, start_text, png_path, json_out, batch_path;
  std::string model_path = s2t::dlm::model::kDefaultModelFile, kinematics = "holonomic", audio_path;
  speech::RecognizerConfig recognizer_config;
  double min_confidence = speech::kRecommendedMinConfidence;
  int samples = 16;
  std::uint64_t seed = 0;
  double timeout = 2.0, margin = planning::PlannerOptions{}.safety_margin;
  double projection_time_limit = constraints::ProjectionOptions{}.time_limit_s;
  auto* command_opt = app.add_option("--command", command, "the command, e.g. \"move forward two meters\"");
  auto* map_opt = app.add_option("--map", map_path, "OctoMap .bt or .ot file (none: free space)");
  app.add_option("--scenario", scenario_path, "scenario JSON file (its map and start)")->excludes(map_opt);
  app.add_option("--start", start_text, "start pose x,y,theta (m, rad; default the scenario's start or 0,0,0)");
  app.add_option("--samples", samples, "DLM samples K")->check(CLI::Range(1, 256));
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
  app.add_option("--projection-time-limit", projection_time_limit,
                 "seconds Ipopt may take for each solve of the projection: a wall clock, so a solve cut short\n"
                 "under load gives another path (a long limit makes every run the same)")
      ->check(CLI::Range(0.01, 600.0))
      ->capture_default_str();
  app.add_option("--kinematics", kinematics, "holonomic (a quadruped) or differential")
      ->check(CLI::IsMember({"holonomic", "differential"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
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
  options.projection.time_limit_s = projection_time_limit;
  if (kinematics == "differential") options.projection.kinematics = constraints::Kinematics::kDifferentialDrive;
  planning::PlanQuery query;
  query.samples = samples;
  query.seed = seed;
  query.timeout_s = timeout;
  std::shared_ptr<const planning::World> world;  // null: free space around the start
  std::string map_name;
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
    std::ifstream in(batch_path);
    if (!in) {
      std::cerr << "dlm-plan: cannot read " << batch_path << "\n";
      return kExitBadInput;
    }
    std::string line;
    while (std::getline(in, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      query.command = line;
      const planning::PlanResult r = planner.plan(query);
      emit(resultJson(r), json_out, json_stream);
      if (!quiet) printSummary(r);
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
  emit(resultJson(r), json_out, json_stream);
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
