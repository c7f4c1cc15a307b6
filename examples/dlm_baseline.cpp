// dlm-baseline: trains the paper's comparison models (issue 18) on the DLM's training set and
// evaluates them, or the DLM, with the paper's metrics and the motion measures.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "dlm/model/threads.h"
#include "dlm/synthetic/dataset_file.h"
#include "dlm/training/baseline_training.h"
#include "dlm/training/evaluation.h"

namespace {

using namespace s2t::dlm;

void drawBar(const training::BaselineProgress& p) {
  std::fprintf(stderr, "\rstep %d/%d  loss %.4f  lr %.2e  elapsed %.0f s   ", p.step, p.total, p.loss, p.learning_rate,
               p.elapsed_s);
}

int train(const std::string& kind, const std::string& dataset_path, const std::string& out,
          training::BaselineTrainingConfig config) {
  config.kind = training::baselineKindOf(kind);
  synthetic::Dataset train;
  if (config.kind == training::BaselineKind::kRuleParser) {
    train.horizon = 22, train.time_step = 1.0f;  // the data's; nothing is read
  } else {
    train = synthetic::readDataset(dataset_path);
    if (train.split != synthetic::Split::Train) throw std::runtime_error(dataset_path + ": not a training set");
  }
  training::BaselineTrainingReport report;
  const auto baseline = training::trainBaseline(
      config, train, &report, [](const std::string& line) { std::cerr << line << "\n"; },
      [](const training::BaselineProgress& p) {
        if (p.step % 10 == 0 || p.step == p.total) drawBar(p);
      });
  std::cerr << "\n";
  baseline->save(out);
  std::printf("%s\ntrained %d steps in %.0f s (loss: first 50 %.4f, last 50 %.4f); %lld parameters; wrote %s\n",
              baseline->describe().c_str(), report.steps, report.seconds, report.meanLossOfFirst(50),
              report.meanLossOfLast(50), static_cast<long long>(baseline->parameterCount()), out.c_str());
  return 0;
}

int evaluate(const std::string& model_path, bool is_dlm, const std::string& test_path, training::EvaluationOptions o,
             const std::string& json_out) {
  const synthetic::Dataset test = synthetic::readDataset(test_path);
  std::shared_ptr<model::DirectiveModel> dlm;
  std::shared_ptr<training::Baseline> baseline;
  training::Sampler sampler;
  std::string name;
  if (is_dlm) {
    dlm = model::DirectiveModel::load(model_path);
    sampler = [&](const std::string& text, const model::SampleOptions& s) { return dlm->sample(text, s); };
    name = "DLM";
  } else {
    baseline = training::loadBaseline(model_path);
    sampler = [&](const std::string& text, const model::SampleOptions& s) { return baseline->sample(text, s); };
    name = training::baselineName(baseline->kind());
  }
  o.motion_measures = true;
  const auto show = [](double f) { std::fprintf(stderr, "\revaluating %5.1f %%", 100 * f); };
  const training::EvaluationResult r = training::evaluateSampler(sampler, test, o, show);
  std::cerr << "\n";
  const training::MotionMeasures& m = r.motion;
  std::printf(
      "%s on %s: commands %zu (refused %zu)  SR %.1f %%  pose SR %.1f %%  RMSE %.1f cm  MAOE %.2f deg  "
      "shape %.1f cm  arc share %.0f %% (demonstrations %.0f %%)  style gap %.0f pp  both styles %.0f %%  "
      "inference median %.1f ms\n",
      name.c_str(), test_path.c_str(), r.commands, r.refused, 100 * r.success_rate, 100 * r.pose_success_rate,
      r.rmse_cm, r.maoe_deg, m.shape_cm, 100 * m.arc_share, 100 * m.demo_arc_share, 100 * m.style_gap,
      100 * m.both_styles, r.median_inference_ms);
  const nlohmann::json j = {{"model", model_path},
                            {"name", name},
                            {"describe", is_dlm ? "DLM (diffusion policy)" : baseline->describe()},
                            {"parameters", is_dlm ? dlm->parameterCount() : baseline->parameterCount()},
                            {"test", test_path},
                            {"stride", o.stride},
                            {"samples", o.sampling.samples},
                            {"commands", r.commands},
                            {"refused", r.refused},
                            {"success_rate", r.success_rate},
                            {"pose_success_rate", r.pose_success_rate},
                            {"rmse_cm", r.rmse_cm},
                            {"maoe_deg", r.maoe_deg},
                            {"median_final_error_cm", r.median_final_error_cm},
                            {"median_inference_ms", r.median_inference_ms},
                            {"p95_inference_ms", r.p95_inference_ms},
                            {"shape_commands", m.commands},
                            {"shape_cm", m.shape_cm},
                            {"style_commands", m.style_commands},
                            {"arc_share", m.arc_share},
                            {"demo_arc_share", m.demo_arc_share},
                            {"style_gap", m.style_gap},
                            {"both_styles", m.both_styles}};
  if (!json_out.empty()) {
    std::ofstream f(json_out);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error(json_out + ": cannot write the JSON");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The paper's model comparison (issue 18): baselines trained on the DLM's training set with its\n"
      "standardizer, tokenizer, encoder and training recipe, and their evaluation beside the DLM.\n"
      "Baselines (--kind):\n"
      "  rule             no learning: the standardized text parsed into the COMMANDS.md directive and\n"
      "                   driven turn-then-go by one fixed driver (one path, repeated K times)\n"
      "  regression       the DLM network regressing the whole trajectory in one pass (one path, K times)\n"
      "  autoregressive   DLM encoder + causal decoder writing each pose as x, y, theta bin tokens (sampled)\n"
      "  discrete-action  DLM encoder + policy choosing speed x turn bins per step from the pose so far,\n"
      "                   cloned offline from the demonstrations (sampled)\n"
      "`train` writes a baseline file; `eval` scores a baseline file, or the DLM with --dlm, on a test set:\n"
      "SR, pose SR, RMSE, MAOE, inference time, and the motion measures (shape distance to the nearest\n"
      "held-out driver's demonstration; share of arcing samples against the demonstrations').\n\n"
      "Exit codes: 0 done, 1 bad file or data, 2 usage."};
  app.require_subcommand(1);
  training::BaselineTrainingConfig config;
  std::string kind, dataset_path = "data/train.s2td", out, model_path, test_path = "data/test.s2td", json_out;
  int threads = 1;
  bool is_dlm = false;
  training::EvaluationOptions o;
  o.stride = 20;

  auto* tr = app.add_subcommand("train", "train one baseline and write its file");
  tr->add_option("--kind", kind, "rule, regression, autoregressive or discrete-action")->required();
  tr->add_option("--dataset", dataset_path, "training set (.s2td from dlm-dataset; not read for rule)")
      ->capture_default_str();
  tr->add_option("--out", out, "baseline file to write")->required();
  tr->add_option("--steps", config.steps, "training steps (the schedule's length)")->capture_default_str();
  tr->add_option("--max-minutes", config.max_minutes, "stop after this wall time (0: none)")->capture_default_str();
  tr->add_option("--batch", config.batch, "batch size")->capture_default_str();
  tr->add_option("--learning-rate", config.learning_rate, "peak learning rate")->capture_default_str();
  tr->add_option("--warmup", config.warmup, "warm-up steps")->capture_default_str();
  tr->add_option("--seed", config.seed, "weights and batches")->capture_default_str();
  tr->add_option("--width", config.shape.width, "d of the encoder and heads")->capture_default_str();
  tr->add_option("--encoder-layers", config.shape.encoder_layers, "encoder layers")->capture_default_str();
  tr->add_option("--threads", threads, "LibTorch threads")->capture_default_str();

  auto* ev = app.add_subcommand("eval", "evaluate a baseline file (or the DLM with --dlm) on a test set");
  ev->add_option("--model", model_path, "baseline file, or DLM model file with --dlm")->required();
  ev->add_flag("--dlm", is_dlm, "--model is a DLM model file (models/dlm.model)");
  ev->add_option("--test", test_path, "test set (.s2td)")->capture_default_str();
  ev->add_option("--stride", o.stride, "take every n-th command")->capture_default_str();
  ev->add_option("--limit", o.limit, "at most this many commands (0: all)")->capture_default_str();
  ev->add_option("--samples", o.sampling.samples, "K samples per command")->capture_default_str();
  ev->add_option("--json", json_out, "write the result as JSON to this file");
  ev->add_option("--threads", threads, "LibTorch threads")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  model::configureThreads(threads);
  try {
    if (*tr) return train(kind, dataset_path, out, config);
    return evaluate(model_path, is_dlm, test_path, o, json_out);
  } catch (const std::exception& e) {
    std::cerr << "dlm-baseline: " << e.what() << "\n";
    return 1;
  }
}
