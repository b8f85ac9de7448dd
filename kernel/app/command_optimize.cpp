// skillforge optimize CONFIG [--seed N] [--out DIR] [--resume DIR] [--budget N] [--simulator FILE] [--behaviour FILE]
#include <atomic>
#include <csignal>
#include <iostream>
#include <unistd.h>

#include "commands.hpp"
#include "experiment_options.hpp"
#include "optimization/optimize_job.hpp"

namespace skillforge::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void onInterrupt(int) { g_stop = true; }

}  // namespace

void addOptimizeCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("optimize", "Run an optimization and write its run directory");
  struct Args {
    std::string config, out, resume, simulator, behaviour;
    std::optional<std::uint64_t> seed, budget;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("CONFIG", args->config, "the config file")->required();
  addSeedOption(*cmd, args->seed);
  cmd->add_option("--out", args->out, "the run directory (default: <output>/<name>/seed<N>-<time>)");
  cmd->add_option("--resume", args->resume,
                  "continue the interrupted run in this directory, from its log (refused when an input changed)");
  cmd->add_option("--budget", args->budget,
                  "stop after this many evaluations instead of the config's budget (with --resume: go on longer)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 53));
  addSimulatorOption(*cmd, args->simulator);
  addBehaviourOption(*cmd, args->behaviour, "start from this behaviour file");
  cmd->callback([args, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    kernel::OptimizeOverrides overrides;
    overrides.seed = args->seed;
    overrides.evaluations = args->budget;
    overrides.experiment = {simulatorReplacement(args->simulator), behaviourReplacement(args->behaviour), {}};
    kernel::OptimizeJob job(args->config, registry, overrides);
    if (!args->resume.empty() && !args->out.empty())
      throw InputError("--resume DIR continues the run in DIR; do not give --out with it");
    const std::filesystem::path dir = !args->resume.empty() ? std::filesystem::path(args->resume)
                                      : args->out.empty()   ? job.defaultRunDirectory()
                                                            : std::filesystem::path(args->out);

    // Ctrl-C ends the run after the batch in flight, with its files written.
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    kernel::RunOptions options;
    options.resume = !args->resume.empty();
    options.progress_bar = isatty(STDOUT_FILENO) != 0;
    options.stop = &g_stop;
    const kernel::OptimizeOutcome outcome = job.run(dir, std::cout, options);
    if (!outcome.controller) return;  // an MPI worker rank: rank 0 reports
    std::cout << "stopped: " << outcome.stop_reason << " after " << outcome.evaluations << " evaluations\n";
    if (outcome.found_any) std::cout << "best fitness: " << outcome.best_fitness << '\n';
    std::cout << "run directory: " << outcome.run_dir.string() << '\n';
    exit_code = outcome.stop_reason == "interrupted" ? 130 : 0;
  });
}

}  // namespace skillforge::cli
