// dlm-eval: the paper's metrics for a trained model on the held-out test set.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dlm/model/threads.h"
#include "dlm/synthetic/dataset_file.h"
#include "dlm/training/evaluation.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Evaluate a DLM model on the held-out test set: success rate (final position of the consensus\n"
      "within 10 cm of the COMMANDS.md pose), RMSE (cm) and MAOE (deg) against the demonstration,\n"
      "and the median inference time of one command (K samples).\n\n"
      "Exit codes: 0 done, 1 bad model or dataset, 2 usage."};
  std::string model_path = s2t::dlm::model::kDefaultModelFile, test_path, corruption, json_out, failures_out,
              scores_out;
  s2t::dlm::training::EvaluationOptions o;
  int threads = 0;
  std::uint64_t dataset_seed = 1;
  app.add_option("--model", model_path, "model file")->capture_default_str();
  std::string set = "test";
  app.add_option("--test", test_path, "test set (.s2td); default: generate --set from --dataset-seed");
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
  app.add_flag("!--no-atld", o.sampling.atld, "do not cut the samples with ATLD (ablation)");
  app.add_option("--corrupt", corruption, "corrupt each command: dropout, truncation or mixed")
      ->check(CLI::IsMember({"dropout", "truncation", "mixed"}));
  app.add_option("--threads", threads, "LibTorch threads (default: all cores)");
  app.add_option("--json", json_out, "write the result as JSON to this file ('-' for standard output)");
  app.add_option("--failures", failures_out,
                 "write every missed command (text, standardized text, expected and reached final pose) "
                 "as tab-separated lines to this file");
  app.add_option("--scores", scores_out,
                 "write every command's success, RMSE (cm) and MAOE (deg) as tab-separated lines to this file");
  int floor_demos = 0;
  app.add_option("--driver-floor", floor_demos,
                 "score no model but the consensus of N demonstrations per training driver of each test "
                 "directive: the RMSE and MAOE floor of any model trained on those drivers (--model is "
                 "not read)")
      ->check(CLI::Range(1, 100));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (corruption == "dropout") o.corruption = s2t::dlm::synthetic::CorruptionKind::kWordDropout;
  if (corruption == "truncation") o.corruption = s2t::dlm::synthetic::CorruptionKind::kTruncation;
  if (corruption == "mixed") o.corruption = s2t::dlm::synthetic::CorruptionKind::kMixedSpeaker;
  s2t::dlm::model::configureThreads(threads);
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
        {"p95_inference_ms", r.p95_inference_ms}};
    std::printf(
        "commands %zu (refused %zu)  SR %.1f %%  RMSE %.1f cm  MAOE %.2f deg  median final error %.1f cm  "
        "inference median %.1f ms (p95 %.1f)  pose SR (heading within %.0f deg too) %.1f %%\n",
        r.commands, r.refused, 100 * r.success_rate, r.rmse_cm, r.maoe_deg, r.median_final_error_cm,
        r.median_inference_ms, r.p95_inference_ms, o.heading_tolerance * 180.0 / M_PI, 100 * r.pose_success_rate);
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
    if (json_out == "-")
      std::cout << j.dump(2) << "\n";
    else if (!json_out.empty())
      std::ofstream(json_out) << j.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "dlm-eval: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
