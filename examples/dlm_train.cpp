// dlm-train: trains the Directive Language Model from a config file.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "dlm/model/threads.h"
#include "dlm/synthetic/dataset_file.h"
#include "dlm/training/trainer.h"

namespace {

std::atomic<bool> g_interrupted{false};

std::string clock(double seconds) {
  const int s = static_cast<int>(seconds);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

void drawBar(const s2t::dlm::training::TrainingProgress& p) {
  const int width = 30, filled = static_cast<int>(width * double(p.step) / p.total);
  const double eta = p.steps_per_second > 0 ? (p.total - p.step) / p.steps_per_second : 0;
  std::fprintf(stderr, "\r%s[%s%s] %d/%d  loss %.4f  lr %.2e  %.1f steps/s  elapsed %s  ETA %s ",
               p.pretraining ? "masked LM " : "", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), p.step, p.total, p.loss, p.learning_rate, p.steps_per_second,
               clock(p.elapsed_s).c_str(), clock(eta).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Train the Directive Language Model (text encoder + diffusion policy) by behaviour cloning on the\n"
      "synthetic demonstrations. The config file fixes everything (seeds, network shape, schedule);\n"
      "the same config gives the same weights. A checkpoint is written every `checkpoint_every` steps;\n"
      "run the same command again to resume from it. Ctrl-C stops at the next step (the last\n"
      "checkpoint is kept). The EMA weights are written to --out at the end.\n\n"
      "Exit codes: 0 trained, 1 bad config, dataset or I/O, 2 usage, 130 interrupted."};
  std::string config_path = "models/dlm_config.json", out = s2t::dlm::model::kDefaultModelFile, dataset_path,
              checkpoint;
  int threads = 0, batch_threads = 1;
  app.add_option("--config", config_path, "training config JSON")->capture_default_str();
  app.add_option("--out", out, "model file to write")->capture_default_str();
  app.add_option("--dataset", dataset_path,
                 "training set (.s2td from dlm-dataset); default: generate it from the config's dataset_seed");
  app.add_option("--checkpoint", checkpoint, "checkpoint file (default: --out with .ckpt)");
  app.add_option("--threads", threads, "LibTorch intra-op threads (default: LibTorch's own)");
  app.add_option("--batch-threads", batch_threads,
                 "split each batch over N threads, each with its own copy of the network (faster where\n"
                 "cores are free; the weights differ from 1 thread's by rounding; the shipped model: 1)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (checkpoint.empty()) checkpoint = out + ".ckpt";
  s2t::dlm::model::configureThreads(threads);
  std::signal(SIGINT, [](int) { g_interrupted = true; });
  try {
    const s2t::dlm::training::TrainingConfig config = s2t::dlm::training::TrainingConfig::load(config_path);
    s2t::dlm::synthetic::Dataset train;
    if (!dataset_path.empty()) {
      train = s2t::dlm::synthetic::readDataset(dataset_path);
      if (train.split != s2t::dlm::synthetic::Split::Train)
        throw std::runtime_error(dataset_path + ": not a training set");
    } else {
      std::cerr << "generating the training set from dataset seed " << config.dataset_seed << "\n";
      train = s2t::dlm::synthetic::generate(s2t::dlm::synthetic::DatasetConfig::training(config.dataset_seed));
    }
    s2t::dlm::training::Trainer trainer(config, train, [](const std::string& line) { std::cerr << line << "\n"; });
    trainer.setBatchThreads(batch_threads);
    const int step = trainer.run(checkpoint, [](const s2t::dlm::training::TrainingProgress& p) {
      if (p.step % 10 == 0 || p.step == p.total) drawBar(p);
      if (g_interrupted) throw std::runtime_error("interrupted");
    });
    std::cerr << "\n";
    trainer.emaModel()->save(out);
    std::cout << "trained " << step << " steps; wrote " << out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "\ndlm-train: " << e.what() << "\n";
    return g_interrupted ? 130 : 1;
  }
  return 0;
}
