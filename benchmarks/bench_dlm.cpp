// Inference latency of the shipped DLM: one sample() call (standardize, tokenize, encode, K DDIM
// samples, ATLD, consensus) for K = 1, 16, 64 and DDIM steps 5, 10, 20 (Google Benchmark), and
// with --compare, the fast inference path against the straightforward one (SampleOptions::path)
// and against itself with independent noise (SampleOptions::antithetic false), timed alternately
// in one run, with each path's time by stage (SampleTimings).
// Run: build/benchmarks/bench_dlm [--model models/dlm.model] [--threads N] [--benchmark_repetitions=5]
//      build/benchmarks/bench_dlm --compare [--rounds 50] [--samples 16] [--ddim 10] [--threads N]
//          [--sample-threads N]: also the fast path with SampleOptions::threads = N
//      build/benchmarks/bench_dlm --trace FILE [--rounds N]: LibTorch's profiler trace of N fast calls
// --threads: LibTorch's intra-op threads (default: LibTorch's own choice); BLAS always runs on one.

#include <benchmark/benchmark.h>
#include <sys/utsname.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "torch/csrc/autograd/profiler_legacy.h"

namespace {

namespace model = s2t::dlm::model;

std::shared_ptr<model::DirectiveModel> g_model;

const char* const kCommands[] = {"move forward five meters", "turn slightly right", "go 4 meters to the left",
                                 "I'm standing behind you, three meters"};

void BM_Sample(benchmark::State& state) {
  model::SampleOptions o;
  o.samples = static_cast<int>(state.range(0));
  o.ddim_steps = static_cast<int>(state.range(1));
  std::size_t i = 0;
  for (auto _ : state) {
    o.seed = i;
    benchmark::DoNotOptimize(g_model->sample(kCommands[i++ % 4], o));
  }
}
BENCHMARK(BM_Sample)
    ->ArgNames({"K", "ddim"})
    ->ArgsProduct({{1, 16, 64}, {5, 10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 ? v[mid] : (v[mid - 1] + v[mid]) / 2;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

/// CPU time of this thread (ms): on a loaded machine, what a call cost without the time slices
/// other processes took (with LibTorch on one thread, all its work runs on the caller's).
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

/// Every call's stage times of one path, by stage name, in the order they are printed.
struct PathTimes {
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> stages;
  void add(const std::string& name, double ms) {
    if (!stages.count(name)) order.push_back(name);
    stages[name].push_back(ms);
  }
  void add(const model::SampleTimings& t, double wall_ms, double cpu_ms) {
    add("standardize + tokenize", t.prepare_ms);
    add("encode the text", t.encode_ms);
    add("fast path set-up (once per part)", t.setup_ms);
    double network = 0;
    for (std::size_t i = 0; i < t.step_ms.size(); ++i) {
      add("network call, DDIM step " + std::to_string(i + 1), t.step_ms[i]);
      network += t.step_ms[i];
    }
    add("network calls, all steps", network);
    add("DDIM updates + noise, all steps", t.update_ms);
    add("waiting for the other threads' samples", t.wait_ms);
    add("features -> poses", t.decode_ms);
    add("consensus", t.consensus_ms);
    add("ATLD", t.atld_ms);
    add("sample(), inside", t.total_ms);
    add("sample(), wall", wall_ms);
    add("sample(), CPU time of the calling thread", cpu_ms);
  }
};

/// One way of sampling that --compare times: the inference path, the fast path's threads and
/// whether the noise comes in antithetic pairs (SampleOptions::antithetic).
struct Way {
  std::string name;
  model::InferencePath path;
  int threads;
  bool antithetic = true;
};

/// The ways one after the other on each command (the order rotating every round, so none always
/// runs on a warm cache), on the same commands and seeds; prints a markdown table of medians and
/// each way's ratio to the reference.
int compare(int rounds, int samples, int ddim, int sample_threads) {
  std::vector<Way> ways = {{"reference", model::InferencePath::kReference, 1},
                           {"fast", model::InferencePath::kFast, 1},
                           {"fast, independent noise", model::InferencePath::kFast, 1, false}};
  if (sample_threads > 1)
    ways.push_back(
        {"fast, " + std::to_string(sample_threads) + " threads", model::InferencePath::kFast, sample_threads});
  const std::size_t n = ways.size();
  std::vector<PathTimes> times(n);
  model::SampleOptions o;
  o.samples = samples;
  o.ddim_steps = ddim;
  for (int warm = 0; warm < 4; ++warm)  // first calls allocate and fault in pages: not measured
    for (const Way& w : ways) {
      o.path = w.path;
      o.threads = w.threads;
      o.antithetic = w.antithetic;
      g_model->sample(kCommands[warm % 4], o);
    }
  for (int r = 0; r < rounds; ++r) {
    for (int c = 0; c < 4; ++c) {
      o.seed = static_cast<std::uint64_t>(r * 4 + c);
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t which = (r + j) % n;
        o.path = ways[which].path;
        o.threads = ways[which].threads;
        o.antithetic = ways[which].antithetic;
        const double cpu_start = threadCpuMs();
        const auto start = std::chrono::steady_clock::now();
        const model::MotionSamples m = g_model->sample(kCommands[c], o);
        const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        times[which].add(m.timings, wall, threadCpuMs() - cpu_start);
      }
    }
  }
  std::printf("\nK = %d, %d DDIM steps, %d calls per way (%d rounds of the 4 commands), medians in ms:\n\n", samples,
              ddim, rounds * 4, rounds);
  std::string header = "| stage |", rule = "|---|";
  for (const Way& w : ways) header += " " + w.name + " |", rule += "---|";
  for (std::size_t w = 1; w < n; ++w) header += " reference / " + ways[w].name + " |", rule += "---|";
  std::printf("%s\n%s\n", header.c_str(), rule.c_str());
  for (const std::string& name : times[0].order) {
    std::printf("| %s |", name.c_str());
    for (std::size_t w = 0; w < n; ++w) std::printf(" %.3f |", median(times[w].stages[name]));
    for (std::size_t w = 1; w < n; ++w) {
      const double a = median(times[0].stages[name]), b = median(times[w].stages[name]);
      std::printf(" %.2f |", b > 0 ? a / b : 0.0);
    }
    std::printf("\n");
  }
  std::printf("\nsample(), wall, p10 / median / p90 (ms):");
  for (std::size_t w = 0; w < n; ++w) {
    const auto& wall = times[w].stages["sample(), wall"];
    std::printf(" %s %.2f / %.2f / %.2f%s", ways[w].name.c_str(), quantile(wall, 0.1), median(wall),
                quantile(wall, 0.9), w + 1 < n ? ";" : "\n");
  }
  return 0;
}

/// LibTorch's operator-level trace (chrome://tracing JSON) of `calls` fast-path calls, after warm-up.
int trace(const std::string& file, int calls, int samples, int ddim) {
  model::SampleOptions o;
  o.samples = samples;
  o.ddim_steps = ddim;
  for (int i = 0; i < 4; ++i) g_model->sample(kCommands[i], o);
  torch::autograd::profiler::RecordProfile guard(file);
  for (int i = 0; i < calls; ++i) g_model->sample(kCommands[i % 4], o);
  std::printf("wrote %s (%d calls)\n", file.c_str(), calls);
  return 0;
}

/// Removes `--name value` from argv; returns the value, or `fallback`.
std::string takeFlag(int& argc, char** argv, const char* name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) {
      const std::string value = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
      return value;
    }
  return fallback;
}

bool takeSwitch(int& argc, char** argv, const char* name) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) {
      for (int j = i; j + 1 <= argc; ++j) argv[j] = argv[j + 1];
      --argc;
      return true;
    }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  // Our own flags, removed before Google Benchmark sees the rest.
  const std::string model_file =
      takeFlag(argc, argv, "--model", std::string(S2T_SOURCE_DIR) + "/" + model::kDefaultModelFile);
  const int threads = std::stoi(takeFlag(argc, argv, "--threads", "0"));
  const bool comparing = takeSwitch(argc, argv, "--compare");
  const int rounds = std::stoi(takeFlag(argc, argv, "--rounds", "50"));
  const int samples = std::stoi(takeFlag(argc, argv, "--samples", "16"));
  const int ddim = std::stoi(takeFlag(argc, argv, "--ddim", "10"));
  const std::string trace_file = takeFlag(argc, argv, "--trace", "");
  const int sample_threads = std::stoi(takeFlag(argc, argv, "--sample-threads", "1"));
  model::configureThreads(threads);
  g_model = model::DirectiveModel::load(model_file);
  utsname u{};
  uname(&u);
  const std::string machine = std::string(u.nodename) + " " + u.sysname + " " + u.release + " " + u.version + " " +
                              u.machine + ", LibTorch threads " + std::to_string(at::get_num_threads());
  const std::string model_line = model_file + " (" + std::to_string(g_model->parameterCount()) + " parameters)";
  if (!trace_file.empty()) return trace(trace_file, rounds, samples, ddim);
  if (comparing) {
    std::printf("command: %s\nmachine: %s\nmodel: %s\n", command.c_str(), machine.c_str(), model_line.c_str());
    return compare(rounds, samples, ddim, sample_threads);
  }
  benchmark::AddCustomContext("command", command);
  benchmark::AddCustomContext("machine", machine);
  benchmark::AddCustomContext("model", model_line);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
