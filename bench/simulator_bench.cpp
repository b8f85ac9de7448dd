// Simulator speed: the real-time factor (simulated seconds per wall second) of the Simbody NAO,
// standing 10 s and over a full forward-kick experiment, in both modes, one instance and two
// instances on two threads. A benchmark, not a test: run it on a quiet machine.
//   ./build/bin/skillforge_bench_simulator [--benchmark_filter=fast]
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "run_job.hpp"

namespace {

using namespace skillforge;
namespace fs = std::filesystem;

std::string config(const std::string& mode, bool kick) {
  const std::string src = SKILLFORGE_SOURCE_DIR;
  std::string text = "simulator = { name = \"simbody\"; mode = \"" + mode + "\"; };\n";
  if (kick)
    text += "behaviour = { file = \"" + src + "/behaviors/forward_kick_right.xml\"; };\n"
            "experiment = { beamBall = [0.17, -0.055]; prepare = \"" + src + "/behaviors/stand.xml\";\n"
            "  useGyroStabilization = true; waitAfter = 6.0; endWhenStill = false; };\n";
  else
    text += "behaviour = { file = \"" + src + "/behaviors/stand.xml\"; };\n"
            "experiment = { waitBefore = 0.0; waitAfter = 10.0; endWhenStill = false; };\n";
  return text;
}

// One job per configuration, shared by the threads (it is read-only once made).
const kernel::RunJob& job(const std::string& mode, bool kick) {
  static std::map<std::string, std::unique_ptr<kernel::RunJob>> jobs;
  static kernel::PluginRegistry registry({fs::path(SKILLFORGE_PLUGIN_DIR)});
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string key = mode + (kick ? "-kick" : "-stand");
  auto& slot = jobs[key];
  if (!slot) {
    const fs::path file = fs::temp_directory_path() / ("skillforge_bench_" + key + ".cfg");
    std::ofstream(file) << config(mode, kick);
    slot = std::make_unique<kernel::RunJob>(file, registry, 1);
  }
  return *slot;
}

void experiment(benchmark::State& state, const std::string& mode, bool kick) {
  const kernel::RunJob& j = job(mode, kick);
  const auto simulator = j.setup().makeSimulator(1);  // one instance per thread
  const ParameterVector values = initialPoint(j.setup().behaviour().parameters());
  double simulated_s = 0;
  for (auto _ : state) {
    const kernel::ExperimentData d = j.setup().run(*simulator, values, 1);
    if (!d.failure.empty()) state.SkipWithError(d.failure.c_str());
    simulated_s += d.simulation_time_s;
  }
  // Per thread: the wall time is the benchmark's own (real time), so the factor is per instance.
  state.counters["simulated_s"] = benchmark::Counter(simulated_s, benchmark::Counter::kAvgThreads);
  state.counters["realtime_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate | benchmark::Counter::kAvgThreads);
}

}  // namespace

BENCHMARK_CAPTURE(experiment, fast_stand10s, std::string("fast"), false)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK_CAPTURE(experiment, fast_kick, std::string("fast"), true)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK_CAPTURE(experiment, compliant_stand10s, std::string("compliant"), false)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2)->Iterations(2);
BENCHMARK_CAPTURE(experiment, compliant_kick, std::string("compliant"), true)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2)->Iterations(2);

BENCHMARK_MAIN();
