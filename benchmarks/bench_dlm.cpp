// Inference latency of the shipped DLM: one sample() call (standardize,
// tokenize, encode, K DDIM samples, ATLD, consensus) for K = 1, 16, 64 and
// DDIM steps 5, 10, 20.
// Run: build/benchmarks/bench_dlm [--model models/dlm.model] [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>
#include <sys/utsname.h>

#include <cstring>
#include <memory>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"

namespace {

std::shared_ptr<s2t::dlm::model::DirectiveModel> g_model;

void BM_Sample(benchmark::State& state) {
  s2t::dlm::model::SampleOptions o;
  o.samples = static_cast<int>(state.range(0));
  o.ddim_steps = static_cast<int>(state.range(1));
  const char* commands[] = {"move forward five meters", "turn slightly right", "go 4 meters to the left",
                            "I'm standing behind you, three meters"};
  std::size_t i = 0;
  for (auto _ : state) {
    o.seed = i;
    benchmark::DoNotOptimize(g_model->sample(commands[i++ % 4], o));
  }
}
BENCHMARK(BM_Sample)
    ->ArgNames({"K", "ddim"})
    ->ArgsProduct({{1, 16, 64}, {5, 10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  std::string command, model = std::string(S2T_SOURCE_DIR) + "/" + s2t::dlm::model::kDefaultModelFile;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  // Our own flag, removed before Google Benchmark sees the rest.
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--model") == 0) {
      model = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
      break;
    }
  s2t::dlm::model::configureThreads(0);
  g_model = s2t::dlm::model::DirectiveModel::load(model);
  utsname u{};
  uname(&u);
  benchmark::AddCustomContext("command", command);
  benchmark::AddCustomContext("machine", std::string(u.nodename) + " " + u.sysname + " " + u.release + " " + u.machine);
  benchmark::AddCustomContext("model", model + " (" + std::to_string(g_model->parameterCount()) + " parameters)");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
