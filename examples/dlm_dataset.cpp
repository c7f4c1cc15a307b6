// dlm-dataset: generates the synthetic training and test sets of the DLM
// (leaders speaking, drivers driving, paraphrase augmentation), writes the
// demonstrations of one directive as JSON for dlm-render, and shows a file.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "dlm/synthetic/dataset_file.h"
#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/driver.h"

namespace {

using namespace s2t::dlm::synthetic;
namespace dlm = s2t::dlm;

void printPlan(const char* what, const DatasetPlan& p) {
  std::printf("%s: %d sessions, %d leader styles, %d driver styles, %d base pairs, %d pairs\n", what, p.sessions,
              p.leader_styles, p.driver_styles, p.base_pairs, p.total_pairs);
}

int generateSets(const std::string& dir, std::uint64_t seed, double scale, bool quiet, bool long_coverage) {
  std::filesystem::create_directories(dir);
  const DatasetConfig training =
      long_coverage ? DatasetConfig::withLongCoverage(DatasetConfig::training(seed)) : DatasetConfig::training(seed);
  for (int i = 0; i < 3; ++i) {
    dlm::synthetic::DatasetConfig cfg = i == 0   ? training
                                        : i == 1 ? DatasetConfig::testSet(seed)
                                                 : DatasetConfig::blindSet(seed);
    cfg.sessions = std::max(1, int(std::lround(cfg.sessions * scale)));
    const char* name = i == 0 ? "train" : i == 1 ? "test" : "blind";
    printPlan(name, dlm::synthetic::plan(cfg));
    const auto t0 = std::chrono::steady_clock::now();
    int last = -1;
    const Dataset ds = generate(cfg, [&](double f) {
      const int pct = int(f * 100);
      if (!quiet && pct / 10 != last / 10) std::fprintf(stderr, "  %s: %3d %%\n", name, pct), last = pct;
    });
    const std::string path = dir + "/" + name + ".s2td";
    dlm::synthetic::writeDataset(ds, path);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("wrote %s: %zu sessions, %zu trajectories, %zu utterances, %ju bytes, %.1f s\n", path.c_str(),
                ds.sessions.size(), ds.trajectories.size(), ds.utterances.size(),
                std::uintmax_t(std::filesystem::file_size(path)), secs);
  }
  return 0;
}

int demos(const std::string& spec, const std::string& command, int count, const std::string& out, std::uint64_t seed) {
  const Directive d = directiveFromSpec(spec);
  const std::string title = (command.empty() ? dlm::synthetic::describe(d) : "\"" + command + "\"") + ": " +
                            std::to_string(count) + " synthetic drivers";
  nlohmann::json paths = nlohmann::json::array();
  std::vector<s2t::geometry::Path2> all;
  for (int i = 0; i < count; ++i) {
    const Demonstration demo = demonstrate(d, randomDriver(seed + std::uint64_t(i)), seed * 7919 + std::uint64_t(i));
    s2t::geometry::Path2 p{s2t::geometry::Pose2{}};  // the implicit origin, so the drawing starts at the robot
    p.insert(p.end(), demo.poses.begin(), demo.poses.end());
    all.push_back(p);
    nlohmann::json poses = nlohmann::json::array();
    for (const auto& q : p) poses.push_back({q.x, q.y, q.theta});
    paths.push_back({{"label", i == 0 ? "demonstrations" : ""}, {"style", "faint"}, {"poses", poses}});
  }
  nlohmann::json mean = nlohmann::json::array();
  for (std::size_t k = 0; k < all.front().size(); ++k) {
    double x = 0, y = 0, s = 0, c = 0;
    for (const auto& p : all) x += p[k].x, y += p[k].y, s += std::sin(p[k].theta), c += std::cos(p[k].theta);
    mean.push_back({x / count, y / count, std::atan2(s, c)});
  }
  paths.push_back({{"label", "mean"}, {"style", "bold"}, {"poses", mean}});
  nlohmann::json goal = nlohmann::json::array({{0.0, 0.0, 0.0}});
  for (const auto& q : dlm::synthetic::poseChain(d)) goal.push_back({q.x, q.y, q.theta});
  paths.push_back({{"label", "COMMANDS.md pose chain"}, {"style", "normal"}, {"poses", goal}});
  std::ofstream f(out);
  if (!f) throw std::runtime_error("cannot write '" + out + "'");
  f << nlohmann::json{{"title", title}, {"paths", paths}}.dump() << "\n";
  std::printf("wrote %s: %d demonstrations of %s\n", out.c_str(), count, dlm::synthetic::describe(d).c_str());
  return 0;
}

int show(const std::string& path, int records) {
  const Dataset ds = readDataset(path);
  std::printf(
      "%s: %s set, seed %ju, H = %d, dt = %.2f s, %zu leaders, %zu drivers, %zu sessions, %zu trajectories, "
      "%zu utterances\n",
      path.c_str(),
      ds.split == Split::Train  ? "training"
      : ds.split == Split::Test ? "test"
                                : "blind",
      std::uintmax_t(ds.seed), ds.horizon, double(ds.time_step), ds.leaders.size(), ds.drivers.size(),
      ds.sessions.size(), ds.trajectories.size(), ds.utterances.size());
  std::map<std::string, int> kinds;  // what the leaders asked for, by first step
  int sequences = 0;
  for (const Trajectory& t : ds.trajectories) {
    ++kinds[actionName(t.directive.steps.front().action)];
    sequences += t.directive.isSequence();
  }
  std::printf("directives:");
  for (const auto& [k, n] : kinds) std::printf(" %s %d,", k.c_str(), n);
  std::printf(" of which sequences %d\n", sequences);
  const std::size_t stride = std::max<std::size_t>(1, ds.utterances.size() / std::size_t(std::max(records, 1)));
  for (std::size_t n = 0; int(n) < records; ++n) {
    // The offset reaches paraphrases too; with stride 1 (asking for every record) there is none.
    const std::size_t i = n * stride + (stride > 1 ? n % stride : 0);
    if (i >= ds.utterances.size()) break;
    const Utterance& u = ds.utterances[i];
    const Trajectory& t = ds.trajectories[u.trajectory];
    const auto& end = t.poses.back();
    std::printf("[%zu] %s \"%s\"\n     label: %s | driver %s | %d moving poses, end (%.2f, %.2f, %.1f deg)\n", i,
                u.paraphrase ? "paraphrase" : "leader    ", u.text.c_str(),
                dlm::synthetic::describe(t.directive).c_str(), ds.drivers[ds.sessions[t.session].driver].c_str(),
                t.moving_poses, end.x, end.y, end.theta * 180.0 / 3.14159265358979);
  }
  return 0;
}

// The COMMANDS.md row of a directive, as the command-set files name it.
const char* kindOf(const Directive& d) {
  if (d.isSequence()) return "sequence";
  const Step& s = d.steps.front();
  if (s.magnitude == Magnitude::Slight) return "slight_turn";
  if (s.magnitude == Magnitude::Small) return "small_move";
  switch (s.action) {
    case Action::Stop:
      return "stop";
    case Action::Turn:
      return "turn";
    case Action::TurnAround:
      return "turn_around";
    case Action::Goal:
      return "implicit";
    default:
      return actionName(s.action);
  }
}

// A dataset's leader utterances as a command set (the format of tests/dlm/blind/README.md).
int writeCommands(const std::string& path, const std::string& out, bool paraphrases) {
  const Dataset ds = readDataset(path);
  std::ofstream f(out);
  if (!f) throw std::runtime_error("cannot write '" + out + "'");
  f << "command\tx_m\ty_m\ttheta_deg\tparts\tkind\n";
  std::size_t n = 0;
  for (const Utterance& u : ds.utterances) {
    if (u.paraphrase && !paraphrases) continue;
    Directive d = ds.trajectories[u.trajectory].directive;
    // Sets made before 2026-12-16 label "a bit to the left" a 0.5 m move to the side; COMMANDS.md
    // says a slight turn, and the command set carries COMMANDS.md's pose.
    for (Step& s : d.steps)
      if (s.magnitude == Magnitude::Small && (s.action == Action::Left || s.action == Action::Right))
        s = Step::turn(s.action == Action::Left ? 1 : -1, Magnitude::Slight);
    const s2t::geometry::Pose2 g = finalPose(d);
    char row[160];
    std::snprintf(row, sizeof row, "\t%.4f\t%.4f\t%.4f\t%zu\t%s\n", g.x, g.y,
                  s2t::geometry::wrapAngle(g.theta) * 180.0 / s2t::geometry::kPi, d.steps.size(), kindOf(d));
    f << u.text << row;
    ++n;
  }
  if (!f) throw std::runtime_error("could not write '" + out + "'");
  std::printf("wrote %s: %zu %s of %s\n", out.c_str(), n, paraphrases ? "utterances" : "leader commands", path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Synthetic data of the Directive Language Model: sessions in which a leader (14 training / 10 test\n"
      "speech styles) gives directives and a synthetic human driver (19 / 10 driving styles) drives them,\n"
      "with K = 30 meaning-keeping paraphrases per training utterance. Poses follow ../shared/COMMANDS.md,\n"
      "H = 22 poses at dt = 1 s in the robot frame (the origin implicit). Same seed, same bytes.\n\n"
      "Exit codes: 0 done, 1 bad input or file (the message says what), 2 usage."};
  app.require_subcommand(1);

  auto* gen =
      app.add_subcommand("generate", "write train.s2td, test.s2td and blind.s2td to a folder and print the counts");
  std::string dir = "data";
  std::uint64_t seed = 1;
  double scale = 1.0;
  bool quiet = false;
  gen->add_option("--out", dir, "output folder (git ignores data/)")->capture_default_str();
  gen->add_option("--seed", seed, "seed of both sets")->capture_default_str();
  gen->add_option("--scale", scale, "fraction of the paper-sized session counts (for quick trials)")
      ->check(CLI::Range(0.0001, 1.0))
      ->capture_default_str();
  gen->add_flag("--quiet", quiet, "no progress lines");
  bool long_coverage = false;
  gen->add_flag("--long-coverage", long_coverage,
                "a training set that covers long moves and said angles more densely than people ask for them\n"
                "(DatasetConfig::withLongCoverage; the test and blind sets are the same either way)");

  auto* dem = app.add_subcommand("demos", "write the demonstrations of one directive as dlm-render JSON");
  std::string spec, command, json_out;
  int count = 100;
  std::uint64_t demo_seed = 1;
  dem->add_option("--directive", spec,
                  "label spec: 'forward 5', 'left 4', 'turn -30', 'around', 'goal 3 90', 'diagonal 2 45',\n"
                  "'stop', parts joined by ';' (metres, degrees, + = left)")
      ->required();
  dem->add_option("--command", command, "the words it stands for, used as the title");
  dem->add_option("--count", count, "number of drivers")->check(CLI::Range(1, 100000))->capture_default_str();
  dem->add_option("--seed", demo_seed, "seed of the drivers")->capture_default_str();
  dem->add_option("--json", json_out, "output JSON for dlm-render --paths")->required();

  auto* sh = app.add_subcommand("show", "print the header and a few records of a dataset file");
  std::string file;
  int records = 8;
  sh->add_option("file", file, "a .s2td file")->required();
  sh->add_option("--records", records, "records to print, spread over the file")->capture_default_str();

  auto* cmds =
      app.add_subcommand("commands", "write a set's leader utterances with their final poses as a command-set TSV");
  std::string commands_file, commands_out;
  cmds->add_option("file", commands_file, "a .s2td file")->required();
  cmds->add_option("--out", commands_out, "output .tsv (dlm-eval --commands reads it)")->required();
  bool with_paraphrases = false;
  cmds->add_flag("--paraphrases", with_paraphrases,
                 "the paraphrased utterances too (the whole corpus: the speech language model's text)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*gen) return generateSets(dir, seed, scale, quiet, long_coverage);
    if (*dem) return demos(spec, command, count, json_out, demo_seed);
    if (*sh) return show(file, records);
    if (*cmds) return writeCommands(commands_file, commands_out, with_paraphrases);
  } catch (const std::exception& e) {
    std::cerr << "dlm-dataset: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
