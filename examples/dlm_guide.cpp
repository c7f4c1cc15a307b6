// dlm-guide: you are the leader. Type one command after another at the
// prompt; the robot plans each with the planner plugin from where it stands,
// drives it, and says where it is and how far the target is; the session's
// PNG is rewritten after every command. EOF or "quit" ends. Reads standard
// input line by line, so commands may also come from a pipe or a file; with
// --audio it listens instead (a raw 16 kHz stream on standard input, or a WAV
// file) and plans each utterance the voice activity cuts.
// A thin shell over guidance/session.h and speech/listener.h.

#include <ompl/util/Console.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "guidance/session.h"
#include "guidance/session_picture.h"
#include "guidance/trial.h"
#include "maps/scenario.h"
#include "render/map_picture.h"
#include "speech/listener.h"

namespace {

using namespace s2t;
using geometry::kPi;
constexpr int kExitOk = 0, kExitBadInput = 1, kExitUsage = 2;

// Where the target is, as a person standing by the robot would put it.
std::string whereIs(const geometry::Pose2& robot, const Eigen::Vector2d& t) {
  const geometry::Pose2 rel = geometry::relative(robot, {t.x(), t.y(), 0});
  const double deg = std::atan2(rel.y, rel.x) * 180 / kPi;
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << std::hypot(rel.x, rel.y) << " m away, " << std::setprecision(0)
    << std::abs(deg) << " deg " << (deg >= 0 ? "to the left" : "to the right") << " (ahead " << std::setprecision(2)
    << rel.x << " m, left " << rel.y << " m)";
  return s.str();
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OPENBLAS_NUM_THREADS", "1", 0);  // before LibTorch's first call (DESIGN.md)
  CLI::App app{
      "Guide the robot yourself: type one command after another (\"turn left 30 degrees\", \"go\n"
      "forward two meters\", \"I'm behind you, three meters\"). The robot plans each from where it\n"
      "stands and drives it; it prints where it is and how far the target is, and rewrites the PNG.\n"
      "EOF or \"quit\" ends; stdin may be a pipe.\n\n"
      "By voice: --audio - reads raw 16 kHz mono S16_LE audio from standard input and plans every\n"
      "utterance the voice activity detection cuts (pauses of 0.6 s end one), e.g.\n"
      "  arecord -f S16_LE -r 16000 -c 1 | dlm-guide --audio - --scenario scenarios/single_target_clear.json\n"
      "--audio FILE.wav does the same with a recording. A transcript less sure than\n"
      "--min-confidence is answered \"ask to repeat\" and the robot stays.\n\n"
      "Exit codes: 0 ended, 1 bad input, 2 usage."};
  std::string scenario_path = "scenarios/single_target_clear.json", model_path = s2t::dlm::model::kDefaultModelFile;
  std::string png_path = "guide.png";
  std::uint64_t seed = 0;
  std::int64_t layout_seed = -1;
  double radius = 0.5, noise = 0.0, min_confidence = speech::kRecommendedMinConfidence;
  double margin = planning::PlannerOptions{}.safety_margin;
  std::string audio_path;
  speech::RecognizerConfig recognizer_config;
  app.add_option("--scenario", scenario_path, "scenario JSON file (its map, start and targets)")->capture_default_str();
  app.add_option("--model", model_path, "DLM model file")->capture_default_str();
  app.add_option("--png", png_path, "the session's picture, rewritten after every command")->capture_default_str();
  app.add_option("--seed", seed, "random seed of the plans")->capture_default_str();
  app.add_option("--layout-seed", layout_seed,
                 "place robot and targets at random with this seed (default: as the file)");
  app.add_option("--radius", radius, "a target counts as reached within this distance, m")->capture_default_str();
  app.add_option("--tracking-noise", noise, "drift per metre driven, 1 sigma (0: perfect tracking)")
      ->capture_default_str();
  app.add_option("--audio", audio_path, "listen instead of reading lines: - (raw 16 kHz S16_LE on stdin) or FILE.wav");
  app.add_option("--lm", recognizer_config.language_model, "with --audio: the speech language model")
      ->capture_default_str();
  app.add_option("--dict", recognizer_config.dictionary, "with --audio: its pronunciation dictionary")
      ->capture_default_str();
  app.add_option("--min-confidence", min_confidence, "with --audio: ask to repeat under this transcript confidence")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--margin", margin, "safety margin, m: the clearance every plan keeps from obstacles where it can")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }
  dlm::model::configureThreads(0);  // one BLAS thread, LibTorch's default (DESIGN.md)

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  maps::Scenario layout;
  std::shared_ptr<const dlm::model::DirectiveModel> model;
  try {
    layout = maps::loadScenario(scenario_path);
    if (layout_seed >= 0) layout = guidance::layOut(layout, std::uint64_t(layout_seed));
    model = dlm::model::DirectiveModel::load(model_path);
  } catch (const std::exception& e) {
    std::cerr << "dlm-guide: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (layout.targets.empty()) {
    std::cerr << "dlm-guide: " << scenario_path << " has no target\n";
    return kExitBadInput;
  }
  guidance::SessionOptions options;
  options.seed = seed;
  options.tracking_noise = noise;
  options.plan.min_transcript_confidence = min_confidence;
  options.plan.safety_margin = margin;
  std::unique_ptr<speech::Listener> listener;
  speech::Audio recording;
  if (!audio_path.empty()) {
    try {
      if (audio_path != "-") recording = speech::readWav(audio_path);
      listener = std::make_unique<speech::Listener>(std::make_shared<const speech::Recognizer>(recognizer_config));
    } catch (const std::exception& e) {
      std::cerr << "dlm-guide: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  guidance::GuidedSession session(planning::World::fromScenario(layout), model, layout.start, options);

  const bool tty = isatty(STDIN_FILENO);
  std::size_t target = 0;
  auto report = [&] {
    const geometry::Pose2& p = session.pose();
    std::cout << std::fixed << std::setprecision(2) << "robot at " << p.x << ", " << p.y << ", heading "
              << std::setprecision(0) << p.theta * 180 / kPi << " deg; target " << target + 1 << " of "
              << layout.targets.size() << " is " << whereIs(p, layout.targets[target]) << "\n";
  };
  auto picture = [&] {
    const double err = (layout.targets[target] - Eigen::Vector2d(session.pose().x, session.pose().y)).norm();
    char title[256];
    std::snprintf(title, sizeof title, "%s: %zu commands, target %zu at %.2f m", layout.name.c_str(),
                  session.legs().size(), target + 1, err);
    try {
      render::writePng(guidance::pictureOfSession(layout, session.legs(), title), png_path);
    } catch (const std::exception& e) {
      std::cerr << "dlm-guide: " << e.what() << "\n";
    }
  };
  std::cout << "Guide the robot to target 1 (radius " << radius << " m). "
            << (listener ? "Speak commands; the end of the audio ends.\n" : "Type commands; \"quit\" ends.\n");
  report();
  picture();
  // One command: plan, drive, report. True when the session is over.
  auto step = [&](const std::string& text, std::optional<planning::HeardCommand> heard) {
    const guidance::Leg& leg = session.command(text, target, heard);
    std::cout << "  " << planning::toString(leg.status);
    if (!leg.standardized.empty()) std::cout << " (read as \"" << leg.standardized << "\")";
    if (!leg.ignored_words.empty()) {
      std::cout << " (not understood, ignored:";
      for (const std::string& w : leg.ignored_words) std::cout << " " << w;
      std::cout << ")";
    }
    if (leg.status == planning::PlanStatus::kAskToRepeat) {
      std::cout << ": please say it again\n";
      return false;
    }
    if (leg.status == planning::PlanStatus::kAskWhere) {
      std::cout << ": where is that? Say how far and which way (\"the door is 3 m ahead of you\")\n";
      return false;
    }
    std::cout << std::fixed << std::setprecision(2) << ", planned in " << leg.planning_s << " s, drove "
              << geometry::pathLength(leg.executed) << " m in " << std::setprecision(1) << leg.driving_s << " s\n";
    if (leg.collision) {
      std::cout << "  COLLISION: the robot hit an obstacle; the session is over.\n";
      picture();
      return true;
    }
    const double err = (layout.targets[target] - Eigen::Vector2d(session.pose().x, session.pose().y)).norm();
    if (err <= radius) {
      std::cout << std::setprecision(2) << "  target " << target + 1 << " reached, " << err << " m off.\n";
      if (++target == layout.targets.size()) {
        --target;
        picture();
        std::cout << "All targets reached in " << session.legs().size() << " commands.\n";
        return true;
      }
    }
    report();
    picture();
    return false;
  };
  // What the listener heard: an utterance without words is not a command.
  auto hear = [&](const std::vector<speech::HeardUtterance>& heard) {
    for (const speech::HeardUtterance& h : heard) {
      if (h.transcript.text.empty()) {
        std::cout << "(heard a sound at " << std::setprecision(1) << h.start_s << " s, no words)\n";
        continue;
      }
      std::cout << "> " << h.transcript.text << std::setprecision(2) << "   (heard at " << h.start_s
                << " s, confidence " << h.transcript.confidence << ")\n";
      if (step(h.transcript.text, planning::HeardCommand{h.transcript.confidence})) return true;
    }
    return false;
  };
  if (listener && audio_path != "-") {
    bool over = hear(listener->feed(recording.samples.data(), recording.samples.size()));
    if (!over) hear(listener->finish());
  } else if (listener) {
    // 100 ms blocks from the stream; a trailing odd byte is dropped.
    std::vector<char> block(3200);
    bool over = false;
    while (!over) {
      std::cin.read(block.data(), static_cast<std::streamsize>(block.size()));
      const std::streamsize got = std::cin.gcount();
      if (got <= 0) break;
      const speech::Audio a = speech::parseRawPcm(std::string(block.data(), static_cast<std::size_t>(got)));
      over = hear(listener->feed(a.samples.data(), a.samples.size()));
    }
    if (!over) hear(listener->finish());
  } else {
    std::string line;
    while (true) {
      if (tty) std::cout << "> " << std::flush;
      if (!std::getline(std::cin, line)) break;
      const std::string text = trim(line);
      if (text.empty()) continue;
      if (text == "quit" || text == "exit") break;
      if (!tty) std::cout << "> " << text << "\n";
      if (step(text, std::nullopt)) break;
    }
  }
  std::cout << "wrote " << png_path << "\n";
  return kExitOk;
}
