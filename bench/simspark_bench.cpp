// The simspark backend's speed on the official server (docs/simspark.md): a benchmark, not a
// test. Needs rcssserver3d (../shared/rcssserver3d/install.sh installs one).
//  1. overhead: cycles per second of the backend (the plugin, loaded through the kernel: it parses
//     every percept and full state) against a bare protocol client on the same kind of server
//     (the same messages, nothing parsed), in turns, so both see the same machine;
//  2. start-up: a new simulator (server start, handshake, two cycles), and the fresh server an
//     experiment gets from reset(), made ready while the experiment before it ran;
//  3. two servers on two threads against one: forward-kick experiments per second.
//   ./build/bin/skillforge_bench_simspark [--rounds 5] [--cycles 2000] [--kicks 6]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "agent_messages.hpp"
#include "core/plugin_objects.hpp"
#include "monitor_commands.hpp"
#include "optimization/run_job.hpp"
#include "server_installation.hpp"
#include "server_process.hpp"
#include "tcp_connection.hpp"

namespace {

using namespace skillforge;
using namespace skillforge::simspark;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// The bare client: the protocol's messages and nothing else, as fast as the server answers.
double bareCyclesPerSecond(int cycles) {
  const ServerProcess server(findServer("rcssserver3d"), "rcssserver3d", {});
  TcpConnection agent("127.0.0.1", server.agentPort(), 20, 10);
  agent.send(sceneMessage());
  while (!agent.receiveWithin(0.02)) agent.send(kSyncMessage);
  while (agent.receiveWithin(0.05)) {
  }
  agent.send(initMessage(1, "Bare") + std::string(kSyncMessage));
  while (agent.receive().find("(unum") == std::string::npos) agent.send(kSyncMessage);
  TcpConnection monitor("127.0.0.1", server.monitorPort(), 10, 10);
  monitor.send(playModeCommand("PlayOn"));
  monitor.send(kRequestFullState);
  const std::string command = effectorMessage(JointVelocities{}) + std::string(kSyncMessage);
  agent.send(command);
  agent.receive();
  monitor.receive();
  monitor.receive();  // the accept cycle's two
  monitor.send(kRequestFullState);
  const auto started = Clock::now();
  for (int k = 0; k < cycles; ++k) {
    agent.send(command);
    agent.receive();
    monitor.receive();
    monitor.send(kRequestFullState);
  }
  return cycles / secondsSince(started);
}

struct Backend {
  kernel::PluginRegistry registry{{fs::path(SKILLFORGE_PLUGIN_DIR)}};
  kernel::SelectedPlugin simulator;
  Backend() {
    Value group = Value::group();
    group.set("name", Value("simspark"));
    simulator = kernel::selectPlugin(registry, PluginKind::Simulator, group);
  }
  std::unique_ptr<Simulator> make() const { return kernel::makeSimulator(*simulator.plugin, SimulatorContext{simulator.settings, 1, {}}); }
};

double backendCyclesPerSecond(const Backend& backend, int cycles) {
  const auto sim = backend.make();
  const auto started = Clock::now();
  for (int k = 0; k < cycles; ++k) sim->step(JointVelocities{});
  return cycles / secondsSince(started);
}

// The optimized forward kick on the server, its simulator's reset "fresh" or "servos".
const kernel::RunJob& kickJob(const std::string& reset) {
  static kernel::PluginRegistry registry({fs::path(SKILLFORGE_PLUGIN_DIR)});
  static std::map<std::string, std::unique_ptr<kernel::RunJob>> jobs;
  auto& job = jobs[reset];
  if (!job) {
    const fs::path file = fs::temp_directory_path() / ("skillforge_bench_simspark_kick_" + reset + ".cfg");
    const std::string src = SKILLFORGE_SOURCE_DIR;
    std::ofstream(file) << "simulator = { name = \"simspark\"; reset = \"" << reset << "\"; };\n"
                           "behaviour = { file = \"" << src << "/behaviors/forward_kick_right_cmaes.xml\"; };\n"
                           "experiment = { beamBall = [0.17, -0.055]; prepare = \"" << src << "/behaviors/stand.xml\";\n"
                           "  useGyroStabilization = true; waitAfter = 6.0; };\n";
    job = std::make_unique<kernel::RunJob>(file, registry, 1);
  }
  return *job;
}

// Forward-kick experiments per wall second on `threads` simulators, `kicks` each.
double kicksPerSecond(const std::string& reset, int threads, int kicks) {
  const kernel::RunJob& job = kickJob(reset);
  const ParameterVector values = initialPoint(job.setup().behaviour().parameters());
  std::vector<std::unique_ptr<Simulator>> sims;
  for (int t = 0; t < threads; ++t) sims.push_back(job.setup().makeSimulator(1));
  const auto started = Clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int k = 0; k < kicks; ++k) job.setup().run(*sims[static_cast<std::size_t>(t)], values, static_cast<std::uint64_t>(k));
    });
  for (auto& thread : pool) thread.join();
  return threads * kicks / secondsSince(started);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The simspark backend's speed on rcssserver3d"};
  int rounds = 5, cycles = 2000, kicks = 6;
  app.add_option("--rounds", rounds, "measurements of each, in turns");
  app.add_option("--cycles", cycles, "cycles per overhead measurement");
  app.add_option("--kicks", kicks, "forward kicks per thread in the throughput measurement");
  CLI11_PARSE(app, argc, argv);
  try {
    findServer("rcssserver3d");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skillforge_bench_simspark: %s\n", e.what());
    return 2;
  }
  const Backend backend;

  std::vector<double> bare, ours, ratio;
  for (int r = 0; r < rounds; ++r) {
    bare.push_back(bareCyclesPerSecond(cycles));
    ours.push_back(backendCyclesPerSecond(backend, cycles));
    ratio.push_back(bare.back() / ours.back());
  }
  std::printf("overhead: bare client %.0f cycles/s, backend %.0f cycles/s (medians of %d); backend time / bare time "
              "%.3f (median of the %d pairs)\n",
              median(bare), median(ours), rounds, median(ratio), rounds);

  std::vector<double> start, swap_ready, swap_cold;
  const kernel::RunJob& job = kickJob("fresh");
  const ParameterVector values = initialPoint(job.setup().behaviour().parameters());
  for (int r = 0; r < rounds; ++r) {
    auto t = Clock::now();
    const auto sim = backend.make();
    start.push_back(secondsSince(t));
    sim->step(JointVelocities{});
    t = Clock::now();
    sim->reset(1);  // no spare yet: the fresh server is started now
    swap_cold.push_back(secondsSince(t));
    job.setup().run(*sim, values, 1);  // its reset() got the server; the next one is made ready meanwhile
    sim->step(JointVelocities{});
    t = Clock::now();
    sim->reset(2);
    swap_ready.push_back(secondsSince(t));
  }
  std::printf("start-up: new simulator %.3f s; fresh server at reset() %.3f s when made ready during the experiment "
              "before, %.3f s when not (medians of %d)\n",
              median(start), median(swap_ready), median(swap_cold), rounds);

  for (const std::string reset : {"fresh", "servos"}) {
    std::vector<double> one, two, speedup;
    for (int r = 0; r < rounds; ++r) {
      one.push_back(kicksPerSecond(reset, 1, kicks));
      two.push_back(kicksPerSecond(reset, 2, kicks));
      speedup.push_back(two.back() / one.back());
    }
    std::printf("throughput, reset = \"%s\": forward kicks per second, one worker %.2f, two workers on two threads "
                "%.2f; two / one %.2f (median of %d pairs)\n",
                reset.c_str(), median(one), median(two), median(speedup), rounds);
  }
  return 0;
}
