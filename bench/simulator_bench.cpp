// Simulator speed: the real-time factor (simulated seconds per wall second) of every simulator
// side by side in one run, standing 10 s and over a full forward-kick experiment, one instance
// and two instances on two threads: the Simbody NAO in both modes, the server's twin (ode), and
// the official server itself (simspark; skipped, saying why, where rcssserver3d is not
// installed). A benchmark, not a test: run it on a quiet machine.
//   ./build/bin/skillforge_bench_simulator [--benchmark_filter=fast]
#include <benchmark/benchmark.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "optimization/run_job.hpp"

namespace {

using namespace skillforge;
namespace fs = std::filesystem;

// What is simulated: standing 10 s; the hand-made forward kick (it falls on the server's physics,
// and a robot at rest costs ODE little); the optimized one (it stands); 20 cycles of a walk.
enum class Motion { Stand, Kick, OptimizedKick, Walk };

// `simulator`: the simulator group's settings, e.g. name = "simbody"; mode = "fast";
std::string config(const std::string& simulator, Motion motion) {
  const std::string src = SKILLFORGE_SOURCE_DIR;
  std::string text = "simulator = { " + simulator + " };\n";
  const std::string kick_experiment = "experiment = { beamBall = [0.17, -0.055]; prepare = \"" + src +
                                      "/behaviors/stand.xml\";\n  useGyroStabilization = true; waitAfter = 6.0; endWhenStill = false; };\n";
  switch (motion) {
    case Motion::Kick: return text + "behaviour = { file = \"" + src + "/behaviors/forward_kick_right.xml\"; };\n" + kick_experiment;
    case Motion::OptimizedKick:
      return text + "behaviour = { file = \"" + src + "/behaviors/forward_kick_right_cmaes.xml\"; };\n" + kick_experiment;
    case Motion::Walk:
      return text + "behaviour = { file = \"" + src + "/behaviors/walk/FrontS.xml\"; };\n"
             "experiment = { repeat = 20; prepare = \"" + src + "/behaviors/stand.xml\"; waitBefore = 0.5; waitAfter = 1.0; endWhenStill = false; };\n";
    case Motion::Stand: break;
  }
  return text + "behaviour = { file = \"" + src + "/behaviors/stand.xml\"; };\n"
                "experiment = { waitBefore = 0.0; waitAfter = 10.0; endWhenStill = false; };\n";
}

// One job per configuration, shared by the threads (it is read-only once made).
const kernel::RunJob& job(const std::string& simulator, Motion motion) {
  static std::map<std::string, std::unique_ptr<kernel::RunJob>> jobs;
  static kernel::PluginRegistry registry({fs::path(SKILLFORGE_PLUGIN_DIR)});
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  std::string key = simulator + "-" + std::to_string(static_cast<int>(motion));
  for (char& c : key)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  auto& slot = jobs[key];
  if (!slot) {
    const fs::path file = fs::temp_directory_path() / ("skillforge_bench_" + key + ".cfg");
    std::ofstream(file) << config(simulator, motion);
    slot = std::make_unique<kernel::RunJob>(file, registry, 1);
  }
  return *slot;
}

void experiment(benchmark::State& state, const std::string& simulator_settings, Motion motion) {
  std::unique_ptr<Simulator> simulator;
  const kernel::RunJob* found = nullptr;
  try {
    found = &job(simulator_settings, motion);
    simulator = found->setup().makeSimulator(1);  // one instance per thread
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());  // rcssserver3d not installed, say
    for (auto _ : state) {
    }
    return;
  }
  const kernel::RunJob& j = *found;
  const ParameterVector values = initialPoint(j.setup().behaviour().parameters());
  double simulated_s = 0;
  for (auto _ : state) {
    const skillforge::ExperimentOutcome d = j.setup().run(*simulator, values, 1);
    if (!d.failure.empty()) state.SkipWithError(d.failure.c_str());
    simulated_s += d.simulation_time_s;
  }
  // Per thread: the wall time is the benchmark's own (real time), so the factor is per instance.
  state.counters["simulated_s"] = benchmark::Counter(simulated_s, benchmark::Counter::kAvgThreads);
  state.counters["realtime_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate | benchmark::Counter::kAvgThreads);
}

}  // namespace

const std::string kFast = "name = \"simbody\"; mode = \"fast\";", kCompliant = "name = \"simbody\"; mode = \"compliant\";",
                  kTwin = "name = \"ode\";", kServer = "name = \"simspark\";";
#define SIMULATOR_BENCHMARK(NAME, SIMULATOR, MOTION, ITERATIONS)                                       \
  BENCHMARK_CAPTURE(experiment, NAME, SIMULATOR, MOTION)->Unit(benchmark::kMillisecond)->UseRealTime() \
      ->Threads(1)->Threads(2)->Iterations(ITERATIONS)
SIMULATOR_BENCHMARK(fast_stand10s, kFast, Motion::Stand, 20);
SIMULATOR_BENCHMARK(fast_kick, kFast, Motion::Kick, 20);
SIMULATOR_BENCHMARK(fast_optimized_kick, kFast, Motion::OptimizedKick, 20);
SIMULATOR_BENCHMARK(fast_walk, kFast, Motion::Walk, 20);
SIMULATOR_BENCHMARK(twin_stand10s, kTwin, Motion::Stand, 10);
SIMULATOR_BENCHMARK(twin_kick, kTwin, Motion::Kick, 10);
SIMULATOR_BENCHMARK(twin_optimized_kick, kTwin, Motion::OptimizedKick, 10);
SIMULATOR_BENCHMARK(twin_walk, kTwin, Motion::Walk, 10);
SIMULATOR_BENCHMARK(server_stand10s, kServer, Motion::Stand, 3);
SIMULATOR_BENCHMARK(server_kick, kServer, Motion::Kick, 3);
SIMULATOR_BENCHMARK(server_optimized_kick, kServer, Motion::OptimizedKick, 3);
SIMULATOR_BENCHMARK(server_walk, kServer, Motion::Walk, 3);
SIMULATOR_BENCHMARK(compliant_stand10s, kCompliant, Motion::Stand, 2);
SIMULATOR_BENCHMARK(compliant_kick, kCompliant, Motion::Kick, 2);

BENCHMARK_MAIN();
