// bench/optimizers: SkillForge's optimizer plugins against pagmo2 and NLopt on Sphere, Rosenbrock,
// Rastrigin and Ackley (docs/benchmarks.md). Every (cell, seed, algorithm) run is independent, so
// runs are spread over threads and the results do not depend on how many.
//
//   skillforge_bench_optimizers [--seeds 10] [--budget 2500] [--threads 2] [--dimensions 20,60]
//                               [--only sf:cmaes,pagmo:cmaes] [--set sf:cmaes.sigma0=2] [--out DIR]
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "report.hpp"

using namespace skillforge::bench;

namespace {

std::string machineLine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

std::vector<Contestant> selectContestants(const std::vector<std::string>& only, const std::vector<std::string>& overrides) {
  std::vector<Contestant> all = skillforgeContestants(SKILLFORGE_PLUGIN_DIR, overrides);
  for (auto* more : {&pagmoContestants, &nloptContestants})
    for (auto& c : (*more)()) all.push_back(std::move(c));
  if (only.empty()) return all;
  std::vector<Contestant> chosen;
  for (const auto& name : only) {
    auto it = std::find_if(all.begin(), all.end(), [&](const Contestant& c) { return c.name == name; });
    if (it == all.end()) {
      std::string names;
      for (const auto& c : all) names += " " + c.name;
      throw std::runtime_error("--only: no algorithm '" + name + "' (available:" + names + ")");
    }
    chosen.push_back(*it);
  }
  return chosen;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SkillForge's optimizers against pagmo2 and NLopt on analytic functions"};
  std::size_t seeds = 10, budget = 2500;
  unsigned threads = 2;
  std::vector<int> dimensions = {20, 60};
  std::vector<std::string> only, overrides;
  std::string out = "optimizer-bench";
  app.add_option("--seeds", seeds, "runs (instances) per cell and algorithm")->check(CLI::PositiveNumber);
  app.add_option("--budget", budget, "evaluations per run")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "runs in parallel")->check(CLI::PositiveNumber);
  app.add_option("--dimensions", dimensions, "problem dimensions")->delimiter(',');
  app.add_option("--only", only, "algorithms to run (default: all)")->delimiter(',');
  app.add_option("--set", overrides, "change a SkillForge algorithm's setting: sf:cmaes.sigma0=2, sf:cmaes.restartRegime=bipop (repeatable)");
  app.add_option("--out", out, "folder for runs.csv, results.md and results.svg");
  CLI11_PARSE(app, argc, argv);

  try {
    BenchmarkReport report;
    report.cells = allCells(dimensions);
    report.contestants = selectContestants(only, overrides);
    report.budget = budget;
    report.seeds = seeds;
    report.machine = machineLine();
#ifndef SKILLFORGE_BENCH_WITH_PAGMO
    std::cerr << "note: built without pagmo2 (apt install libpagmo-dev): its algorithms are not compared\n";
#endif
#ifndef SKILLFORGE_BENCH_WITH_NLOPT
    std::cerr << "note: built without NLopt (apt install libnlopt-cxx-dev): its algorithms are not compared\n";
#endif

    const std::size_t n_runs = report.cells.size() * seeds * report.contestants.size();
    report.runs.resize(n_runs);
    std::atomic<std::size_t> next{0}, finished{0};
    std::mutex progress;
    std::exception_ptr failure;
    const bool terminal = isatty(fileno(stderr)) != 0;
    const auto start = std::chrono::steady_clock::now();
    auto work = [&] {
      for (std::size_t k; (k = next++) < n_runs;) {
        const std::size_t a = k % report.contestants.size(), s = (k / report.contestants.size()) % seeds,
                          c = k / (report.contestants.size() * seeds);
        const std::uint64_t seed = s + 1;
        try {
          const auto instance = makeInstance(report.cells[c], seed);
          BudgetedObjective objective(instance, noiseSigma(report.cells[c], instance, seed), budget, seed * 104729 + c);
          report.contestants[a].run(RunInput{instance, objective, seed});
          report.runs[k] = {c, a, seed, objective.result(), objective.used()};
        } catch (...) {
          std::lock_guard lock(progress);
          if (!failure) failure = std::current_exception();
          next = n_runs;
        }
        const std::size_t done = ++finished;
        const std::size_t every = terminal ? 100 : std::max<std::size_t>(1, n_runs / 10);
        if (done % every == 0 || done == n_runs) {
          std::lock_guard lock(progress);
          std::fprintf(stderr, terminal ? "\r%zu/%zu runs" : "%zu/%zu runs\n", done, n_runs);
        }
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    if (terminal) std::fprintf(stderr, "\n");
    if (failure) std::rethrow_exception(failure);
    report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::filesystem::create_directories(out);
    report.writeCsv(std::filesystem::path(out) / "runs.csv");
    report.writeMarkdown(std::filesystem::path(out) / "results.md");
    report.writeSvg(std::filesystem::path(out) / "results.svg");
    for (const auto& run : report.runs)
      if (run.evaluations != budget)
        throw std::runtime_error(report.contestants[run.contestant].name + " spent " +
                                 std::to_string(run.evaluations) + " evaluations, not " + std::to_string(budget));
    const auto misses = report.targetMisses();
    std::cout << "wrote " << out << "/results.md, results.svg, runs.csv in " << report.wall_s << " s; "
              << misses.size() << " target(s) missed\n";
    for (const auto& m : misses) std::cout << "  missed: " << m << '\n';
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
