// dlm-eval: the paper's metrics for a trained model on the held-out test set, or the final-pose
// metrics on a command set file (dlm/training/command_set.h).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dlm/model/threads.h"
#include "dlm/synthetic/dataset_file.h"
#include "dlm/training/command_set.h"
#include "dlm/training/evaluation.h"

namespace {

using s2t::dlm::synthetic::CorruptionKind;
using s2t::dlm::training::BinResult;

// The CLI's names; "paper-*" are the paper's sentences read literally (corruption.h).
const std::vector<std::pair<std::string, CorruptionKind>>& corruptionNames() {
  static const std::vector<std::pair<std::string, CorruptionKind>> names = {
      {"dropout", CorruptionKind::kWordDropout},
      {"truncation", CorruptionKind::kTruncation},
      {"mixed", CorruptionKind::kMixedSpeaker},
      {"paper-dropout", CorruptionKind::kPaperDropout},
      {"paper-truncation", CorruptionKind::kPaperTruncation},
      {"paper-mixed", CorruptionKind::kPaperMixedSpeaker}};
  return names;
}

void printBins(const char* title, const std::vector<BinResult>& bins) {
  // RMSE and MAOE columns only where the bins were scored against demonstrations (a test set).
  const bool scored = std::any_of(bins.begin(), bins.end(), [](const BinResult& b) { return b.rmse_cm >= 0; });
  std::printf("%-16s %8s %8s %8s %9s", title, "commands", "refused", "SR %", "pose SR %");
  if (scored) std::printf(" %8s %9s", "RMSE cm", "MAOE deg");
  std::printf("\n");
  for (const BinResult& b : bins) {
    if (b.commands == 0) {
      std::printf("%-16s %8zu %8s %8s %9s", b.bin.c_str(), b.commands, "-", "-", "-");
      if (scored) std::printf(" %8s %9s", "-", "-");
    } else {
      std::printf("%-16s %8zu %8zu %8.1f %9.1f", b.bin.c_str(), b.commands, b.refused, 100 * b.success_rate,
                  100 * b.pose_success_rate);
      if (scored) std::printf(" %8.1f %9.2f", b.rmse_cm, b.maoe_deg);
    }
    std::printf("\n");
  }
}

nlohmann::json binsJson(const std::vector<BinResult>& bins) {
  nlohmann::json a = nlohmann::json::array();
  for (const BinResult& b : bins)
    a.push_back({{"bin", b.bin},
                 {"commands", b.commands},
                 {"refused", b.refused},
                 {"successes", b.successes},
                 {"pose_successes", b.pose_successes},
                 {"success_rate", b.success_rate},
                 {"pose_success_rate", b.pose_success_rate}});
  for (std::size_t i = 0; i < bins.size(); ++i)
    if (bins[i].rmse_cm >= 0) a[i]["rmse_cm"] = bins[i].rmse_cm, a[i]["maoe_deg"] = bins[i].maoe_deg;
  return a;
}

void writeJson(const std::string& path, const nlohmann::json& j) {
  if (path == "-") {
    std::cout << j.dump(2) << "\n";
  } else if (!path.empty()) {
    std::ofstream f(path);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error(path + ": cannot write the JSON");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Evaluate a DLM model on the held-out test set: success rate (final position of the consensus\n"
      "within 10 cm of the COMMANDS.md pose), RMSE (cm) and MAOE (deg) against the demonstration,\n"
      "and the median inference time of one command (K samples). Pose SR, RMSE and MAOE by the\n"
      "directive's largest translation and by its number of steps beside them (RMSE grows with the\n"
      "distance whatever reads the words: --driver-floor gives each bin's floor).\n"
      "With --commands FILE.tsv: the final pose of each command of the file against the pose it gives\n"
      "(position SR, pose SR, refusals, median final error; by kind and by parts; no demonstration,\n"
      "so no RMSE or MAOE). The file: a header line 'command<TAB>x_m<TAB>y_m<TAB>theta_deg<TAB>parts<TAB>kind',\n"
      "then one tab-separated row per command (x, y in m, theta in deg, parts >= 1, a free label).\n\n"
      "Exit codes: 0 done, 1 bad model, dataset or command set, 2 usage."};
  std::string model_path = s2t::dlm::model::kDefaultModelFile, test_path, corruption, json_out, failures_out,
              scores_out;
  s2t::dlm::training::EvaluationOptions o;
  int threads = 0;
  std::uint64_t dataset_seed = 1;
  app.add_option("--model", model_path, "model file")->capture_default_str();
  std::string set = "test";
  auto* test_option =
      app.add_option("--test", test_path, "test set (.s2td); default: generate --set from --dataset-seed");
  std::string commands_path;
  auto* commands_option =
      app.add_option("--commands", commands_path,
                     "score the commands of this tab-separated file against their final poses instead of a test set "
                     "(format above)");
  commands_option->excludes(test_option);
  app.add_option("--set", set,
                 "which set to generate without --test: 'test' (held-out leaders) or 'blind' (the test set's "
                 "directives in phrasings no standardizer rule was written for)")
      ->check(CLI::IsMember({"test", "blind"}))
      ->capture_default_str();
  app.add_option("--dataset-seed", dataset_seed, "seed of the generated test set")->capture_default_str();
  app.add_option("--limit", o.limit, "evaluate only this many commands (0: all)")->capture_default_str();
  app.add_option("--stride", o.stride, "take every n-th command")->capture_default_str();
  app.add_option("--samples", o.sampling.samples, "K samples per command")->capture_default_str();
  app.add_option("--ddim-steps", o.sampling.ddim_steps, "denoising iterations")->capture_default_str();
  app.add_option("--eta", o.sampling.eta, "DDIM stochasticity")->capture_default_str();
  app.add_option_function<std::string>(
         "--noise", [&](const std::string& n) { o.sampling.antithetic = n == "antithetic"; },
         "how the K samples' noise is drawn: antithetic (the default: in pairs, each sample's noise and its "
         "negation) or independent (every sample its own, the sampler before 2026-12-22)")
      ->check(CLI::IsMember({"antithetic", "independent"}));
  app.add_option("--temperature", o.sampling.temperature,
                 "scale of the sampling noise (1: the learnt distribution; below 1: nearer its centre)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 2.0));
  app.add_option_function<std::string>(
         "--consensus",
         [&](const std::string& c) {
           o.sampling.centre = c == "median" ? s2t::dlm::model::Centre::kMedian : s2t::dlm::model::Centre::kMean;
         },
         "how each part's consensus is taken from the K samples: mean (the default) or median")
      ->check(CLI::IsMember({"mean", "median"}));
  app.add_flag("!--no-atld", o.sampling.atld, "do not cut the samples with ATLD (ablation)");
  std::vector<std::string> corruption_choices;
  for (const auto& [name, kind] : corruptionNames()) corruption_choices.push_back(name);
  app.add_option("--corrupt", corruption,
                 "corrupt each command (seeded by its index):\n"
                 "  dropout: one keyword dropped (function words and filler kept)\n"
                 "  truncation: only the first 30-80 % of the words kept\n"
                 "  mixed: 1-3 background words ('coffee', ...) inserted\n"
                 "  paper-dropout: any one word dropped (the paper's 'Single word dropout')\n"
                 "  paper-truncation: a prefix of uniformly random length kept, at least the last word lost\n"
                 "  paper-mixed: a run of 1-3 words of another command of the set inserted")
      ->check(CLI::IsMember(corruption_choices));
  app.add_option("--threads", threads, "LibTorch threads (default: all cores)");
  app.add_option("--json", json_out, "write the result as JSON to this file ('-' for standard output)");
  app.add_option("--failures", failures_out,
                 "write every missed command (text, standardized text, expected and reached final pose) "
                 "as tab-separated lines to this file (with --commands: every row that misses the pose SR, "
                 "with its line, kind and parts)");
  app.add_option("--scores", scores_out,
                 "write every command's success, RMSE (cm) and MAOE (deg) as tab-separated lines to this file");
  int floor_demos = 0;
  app.add_option("--driver-floor", floor_demos,
                 "score no model but the consensus of N demonstrations per training driver of each test "
                 "directive: the RMSE and MAOE floor of any model trained on those drivers (--model is "
                 "not read)")
      ->check(CLI::Range(1, 100))
      ->excludes(commands_option);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  for (const auto& [name, kind] : corruptionNames())
    if (corruption == name) o.corruption = kind;
  s2t::dlm::model::configureThreads(threads);
  if (!commands_path.empty()) {
    try {
      // The file first: a typo in it should not wait for the model to load.
      const s2t::dlm::training::CommandSet set = s2t::dlm::training::readCommandSet(commands_path);
      const auto model = s2t::dlm::model::DirectiveModel::load(model_path);
      const auto show = [](double f) { std::fprintf(stderr, "\revaluating %5.1f %%", 100 * f); };
      const auto r = s2t::dlm::training::evaluateCommandSet(*model, set, o, show);
      std::cerr << "\n";
      std::printf(
          "commands %zu (refused %zu)  SR %.1f %%  pose SR (heading within %.0f deg too) %.1f %%  median final "
          "error %.1f cm  inference median %.1f ms (p95 %.1f)\n",
          r.commands, r.refused, 100 * r.success_rate, o.heading_tolerance * 180.0 / M_PI, 100 * r.pose_success_rate,
          r.median_final_error_cm, r.median_inference_ms, r.p95_inference_ms);
      printBins("kind", r.by_kind);
      printBins("parts", r.by_parts);
      if (!failures_out.empty()) {
        std::ofstream f(failures_out);
        f << "row\tline\tkind\tparts\terror_m\theading_error_deg\texpected_x\texpected_y\texpected_theta"
             "\treached_x\treached_y\treached_theta\ttext\tstandardized\n";
        for (const auto& e : r.per_command) {
          if (e.pose_success) continue;
          f << e.row << '\t' << e.line << '\t' << e.kind << '\t' << e.parts << '\t' << e.final_error << '\t'
            << e.final_heading_error * 180.0 / M_PI << '\t' << e.expected.x << '\t' << e.expected.y << '\t'
            << e.expected.theta << '\t' << e.reached.x << '\t' << e.reached.y << '\t' << e.reached.theta << '\t'
            << e.text << '\t' << e.standardized << '\n';
        }
        if (!f) throw std::runtime_error(failures_out + ": cannot write the failures");
      }
      if (!scores_out.empty()) {
        std::ofstream f(scores_out);
        f << "row\tline\tkind\tparts\trefused\tsuccess\tpose_success\terror_m\theading_error_deg\ttext\n";
        for (const auto& e : r.per_command)
          f << e.row << '\t' << e.line << '\t' << e.kind << '\t' << e.parts << '\t' << e.refused << '\t' << e.success
            << '\t' << e.pose_success << '\t' << e.final_error << '\t' << e.final_heading_error * 180.0 / M_PI << '\t'
            << e.text << '\n';
        if (!f) throw std::runtime_error(scores_out + ": cannot write the scores");
      }
      writeJson(json_out, {{"model", model_path},
                           {"commands_file", commands_path},
                           {"commands", r.commands},
                           {"refused", r.refused},
                           {"corruption", corruption.empty() ? "none" : corruption},
                           {"samples", o.sampling.samples},
                           {"ddim_steps", o.sampling.ddim_steps},
                           {"atld", o.sampling.atld},
                           {"success_rate", r.success_rate},
                           {"pose_success_rate", r.pose_success_rate},
                           {"median_final_error_cm", r.median_final_error_cm},
                           {"median_inference_ms", r.median_inference_ms},
                           {"p95_inference_ms", r.p95_inference_ms},
                           {"by_kind", binsJson(r.by_kind)},
                           {"by_parts", binsJson(r.by_parts)}});
    } catch (const std::exception& e) {
      std::cerr << "dlm-eval: " << e.what() << "\n";
      return 1;
    }
    return 0;
  }
  try {
    const auto model = floor_demos > 0 ? nullptr : s2t::dlm::model::DirectiveModel::load(model_path);
    const s2t::dlm::synthetic::Dataset test =
        test_path.empty()
            ? s2t::dlm::synthetic::generate(set == "blind" ? s2t::dlm::synthetic::DatasetConfig::blindSet(dataset_seed)
                                                           : s2t::dlm::synthetic::DatasetConfig::testSet(dataset_seed))
            : s2t::dlm::synthetic::readDataset(test_path);
    const auto show = [](double f) { std::fprintf(stderr, "\revaluating %5.1f %%", 100 * f); };
    const auto r = floor_demos > 0 ? s2t::dlm::training::evaluateDriverFloor(test, o, floor_demos, show)
                                   : s2t::dlm::training::evaluate(*model, test, o, show);
    std::cerr << "\n";
    const nlohmann::json j = {
        {"model", floor_demos > 0
                      ? "driver floor, " + std::to_string(floor_demos) + " demonstrations per training driver"
                      : model_path},
        {"test", test_path.empty() ? "generated " + set + " set, seed " + std::to_string(dataset_seed) : test_path},
        {"commands", r.commands},
        {"refused", r.refused},
        {"corruption", corruption.empty() ? "none" : corruption},
        {"samples", o.sampling.samples},
        {"ddim_steps", o.sampling.ddim_steps},
        {"atld", o.sampling.atld},
        {"success_rate", r.success_rate},
        {"pose_success_rate", r.pose_success_rate},
        {"rmse_cm", r.rmse_cm},
        {"maoe_deg", r.maoe_deg},
        {"median_final_error_cm", r.median_final_error_cm},
        {"median_inference_ms", r.median_inference_ms},
        {"p95_inference_ms", r.p95_inference_ms},
        {"by_magnitude", binsJson(r.by_magnitude)},
        {"by_steps", binsJson(r.by_steps)}};
    std::printf(
        "commands %zu (refused %zu)  SR %.1f %%  RMSE %.1f cm  MAOE %.2f deg  median final error %.1f cm  "
        "inference median %.1f ms (p95 %.1f)  pose SR (heading within %.0f deg too) %.1f %%\n",
        r.commands, r.refused, 100 * r.success_rate, r.rmse_cm, r.maoe_deg, r.median_final_error_cm,
        r.median_inference_ms, r.p95_inference_ms, o.heading_tolerance * 180.0 / M_PI, 100 * r.pose_success_rate);
    printBins("largest m", r.by_magnitude);
    printBins("steps", r.by_steps);
    if (!failures_out.empty()) {
      std::ofstream f(failures_out);
      f << "utterance\terror_m\texpected_x\texpected_y\texpected_theta\treached_x\treached_y\treached_theta"
           "\ttext\tstandardized\n";
      for (const auto& e : r.per_command) {
        if (e.success) continue;
        f << e.utterance << '\t' << e.final_error << '\t' << e.expected.x << '\t' << e.expected.y << '\t'
          << e.expected.theta << '\t' << e.reached.x << '\t' << e.reached.y << '\t' << e.reached.theta << '\t' << e.text
          << '\t' << e.standardized << '\n';
      }
      if (!f) throw std::runtime_error(failures_out + ": cannot write the failures");
    }
    if (!scores_out.empty()) {
      std::ofstream f(scores_out);
      f << "utterance\tsuccess\trmse_cm\tmaoe_deg\ttext\tpose_success\n";
      for (const auto& c : r.per_command)
        f << c.utterance << '\t' << c.success << '\t' << c.rmse_cm << '\t' << c.maoe_deg << '\t' << c.text << '\t'
          << c.pose_success << '\n';
      if (!f) throw std::runtime_error(scores_out + ": cannot write the scores");
    }
    writeJson(json_out, j);
  } catch (const std::exception& e) {
    std::cerr << "dlm-eval: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
