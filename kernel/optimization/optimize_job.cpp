#include "core/settings_json.hpp"
#include "optimization/optimize_job.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "optimization/progress.hpp"
#include "optimization/run_recorder.hpp"
#include "optimization/thesis_config.hpp"
#include "report/run_report.hpp"
#include "skillforge/random.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;
namespace {

// Independent streams for the optimizer and the evaluation noise, from one run seed.
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  return splitMix64(seed + kSplitMix64Increment * (stream + 1));
}

constexpr std::uint64_t kDefaultEvaluations = 1000;  // when a config gives no budget at all

nlohmann::ordered_json pluginJson(const SelectedPlugin& selected) {
  const PluginInfo& info = selected.plugin->info();
  return {{"name", info.name}, {"version", info.version}, {"settings", settingsJson(selected.settings)}};
}

}  // namespace

SettingsSchema OptimizeJob::schema() {
  SettingsSchema schema = {
      {"name", Value("optimization"), "names the run (its folder under `output`)"},
      {"seed", Value(1), "the run's seed: the same seed repeats the run exactly", 0},
      {"output", Value("runs"), "folder for run directories (relative to the working directory)"},
      listSetting("plugins", Value::Type::String, {},
                  "plugin files to load besides the search path (relative to this config)"),
      {"problem", Value::group(), "a benchmark function to optimize instead of a behaviour"},
      requiredSetting("algorithm", Value::group(), "the optimizer: { name = \"...\"; its settings } or \"name\""),
      {"executor", Value::group(), pluginGroupHelp(PluginKind::Executor, "how batches are evaluated")},
      {"budget", Value::group(), "{ evaluations = N; iterations = M; } (0 = no limit)"},
      {"objective", Value::group(),
       "a behaviour's fitness: an objective plugin's name (\"side_kick\"), or { name = \"...\"; its settings } "
       "(a Lua script: { name = \"lua\"; script = \"file.lua\"; }; the thesis's objectiveScript works too)"},
      {"validation", Value(0), "after the run, score the start and the best again on this many fresh "
                               "experiments: the best of a noisy run is optimistic (0: off)", 0, 100000},
  };
  for (SettingSpec& spec : ExperimentSetup::schema()) {
    spec.required = false;  // a benchmark problem needs no behaviour
    schema.push_back(std::move(spec));
  }
  return schema;
}

OptimizeJob::~OptimizeJob() = default;

OptimizeJob::OptimizeJob(const fs::path& config_file, PluginRegistry& registry, const OptimizeOverrides& overrides)
    : config_file_(config_file) {
  const Settings config = applySchema(readJobConfig(config_file, registry, schema()), schema(), "an optimize config");

  name_ = config.text("name");
  seed_ = overrides.seed ? *overrides.seed : static_cast<std::uint64_t>(config.integer("seed"));
  output_ = config.text("output");

  const SettingsSchema budget_schema = {
      {"evaluations", Value(0), "stop after this many evaluations (0 = no limit; 1000 when no budget is given)", 0},
      {"iterations", Value(0), "stop after this many iterations, ask/tell rounds (0 = no limit)", 0},
  };
  const Settings budget = applySchema(config.at("budget"), budget_schema, "the budget");
  max_evaluations_ = static_cast<std::uint64_t>(budget.integer("evaluations"));
  max_iterations_ = static_cast<std::uint64_t>(budget.integer("iterations"));
  if (config.at("budget").members().empty()) max_evaluations_ = kDefaultEvaluations;
  if (overrides.evaluations) max_evaluations_ = *overrides.evaluations, budget_given_ = true;
  if (max_evaluations_ == 0 && max_iterations_ == 0)
    throw InputError(config.at("budget").where.describe() +
                     ": the budget has no limit; set budget.evaluations or budget.iterations (thesis: nMax)");

  const bool benchmark = !config.at("problem").members().empty();
  const bool behaviour = !config.at("behaviour").members().empty();
  if (benchmark == behaviour)
    throw InputError(config.where.describe() + ": " +
                     (benchmark ? "give 'problem' (a benchmark function) or 'behaviour', not both"
                                : "nothing to optimize: give 'behaviour' (or the thesis's 'behavior') or a benchmark 'problem'"));
  if (benchmark) {
    problem_ = std::make_unique<BenchmarkOptimization>(
        applySchema(config.at("problem"), BenchmarkProblem::schema(), "the benchmark problem"), deriveSeed(seed_, 1));
  } else {
    auto setup = std::make_unique<ExperimentSetup>(config, registry, overrides.experiment);
    problem_ = std::make_unique<BehaviourOptimization>(std::move(setup), objectiveFromConfig(config, registry), deriveSeed(seed_, 1));
  }
  // A skill model's scales reach every optimizer: one out of range is the model's error, named here.
  for (const ParameterSpec& p : problem_->space())
    if (const std::string problem = scaleProblem(p); !problem.empty())
      throw InputError(config.at(benchmark ? "problem" : "behaviour").where.describe() + ": " + problem);
  repetitions_ = problem_->repetitions();
  validation_experiments_ = static_cast<std::uint64_t>(config.integer("validation"));

  algorithm_ = selectPlugin(registry, PluginKind::Optimizer, config.at("algorithm"));
  executor_ = selectPlugin(registry, PluginKind::Executor, config.at("executor"));

  optimizer_ = makeOptimizer(*algorithm_.plugin,
                             OptimizerContext{algorithm_.settings, problem_->space(), deriveSeed(seed_, 0)});
  executor_instance_ = makeExecutor(*executor_.plugin, ExecutorContext{executor_.settings});
  inputs_ = runInputs(config, overrides.experiment, seed_, registry);
}

fs::path OptimizeJob::defaultRunDirectory() const {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  return fs::path(output_) / name_ / ("seed" + std::to_string(seed_) + "-" + stamp);
}

// Each candidate is numExp work items, evaluation e's item r having id e * numExp + r: the
// executor spreads them over its workers, whatever the algorithm's batch.
std::vector<Evaluation> OptimizeJob::evaluateBatch(const std::vector<ParameterVector>& batch, std::uint64_t first_id) {
  const std::size_t reps = static_cast<std::size_t>(repetitions_);
  std::vector<ParameterVector> items;
  items.reserve(batch.size() * reps);
  for (const auto& x : batch)
    for (std::size_t r = 0; r < reps; ++r) items.push_back(x);
  const std::vector<Evaluation> results = executor_instance_->evaluate(items, first_id * reps);
  std::vector<Evaluation> out;
  for (std::size_t k = 0; k < batch.size(); ++k)
    out.push_back(combineRepetitions({results.begin() + std::ptrdiff_t(k * reps),
                                      results.begin() + std::ptrdiff_t((k + 1) * reps)}));
  return out;
}

// The winner of many noisy evaluations is the luckiest as much as the best: scoring it (and the
// start) again on experiments no candidate has seen tells how good it really is.
nlohmann::ordered_json OptimizeJob::validate(const ParameterVector& start, const ParameterVector& best,
                                             std::ostream& log) {
  constexpr std::uint64_t kFreshIds = std::uint64_t{1} << 48;  // beyond any run's own work items
  const std::size_t n = static_cast<std::size_t>(validation_experiments_);
  std::vector<ParameterVector> items(n, start);
  items.insert(items.end(), n, best);
  const std::vector<Evaluation> results = executor_instance_->evaluate(items, kFreshIds);
  const Evaluation initial = combineRepetitions({results.begin(), results.begin() + std::ptrdiff_t(n)});
  const Evaluation optimized = combineRepetitions({results.begin() + std::ptrdiff_t(n), results.end()});
  auto describe = [&](const Evaluation& e) {
    nlohmann::ordered_json out = {{"fitness", e.failure.empty() ? nlohmann::ordered_json(e.fitness) : nullptr}};
    if (!e.failure.empty()) out["failure"] = e.failure;
    out["behaviour"] = problem_->summarizeBest(e);
    return out;
  };
  log << "validated on " << n << " fresh experiments each: start " << initial.fitness << ", best " << optimized.fitness
      << '\n';
  return {{"experiments", n}, {"initial", describe(initial)}, {"best", describe(optimized)}};
}

// numExp repetitions of an experiment without any noise would all be the same: try the starting
// point's, and if they are, run one per candidate and say so. Deterministic, so a resumed run
// decides the same.
void OptimizeJob::checkRepetitions(std::ostream& log) {
  auto* behaviour = dynamic_cast<BehaviourOptimization*>(problem_.get());
  if (!behaviour || repetitions_ < 2) return;
  const ParameterVector start = initialPoint(problem_->space());
  const std::vector<Evaluation> probe = executor_instance_->evaluate({start, start}, 0);
  if (probe[0].stop_run || probe[1].stop_run) return;  // evaluation 0 will log the error and stop
  if (probe[0].failure == probe[1].failure && probe[0].fitness == probe[1].fitness && probe[0].data == probe[1].data) {
    behaviour->runOnce();
    repetitions_ = 1;
    repetitions_note_ = "numExp = " + std::to_string(repetitions_) +
                        ", but the simulator has no noise (beam, sensors): every repetition would be the same, "
                        "so each candidate runs one experiment";
    log << "note: " << repetitions_note_ << '\n';
  }
}

void OptimizeJob::writeReport(const fs::path& run_dir, const BestSoFar& best, std::ostream& log) const {
  try {
    std::vector<Replay> replays;
    const auto reps = static_cast<std::uint64_t>(problem_->repetitions());
    if (best.any) {
      // Evaluation e's first experiment is work item e * numExp: run again, it is the same experiment.
      if (auto initial = problem_->replayOf(initialPoint(problem_->space()), 0, "initial behaviour (evaluation 0, experiment 1)"))
        replays.push_back(std::move(*initial));
      if (auto optimized = problem_->replayOf(best.parameters, best.evaluation * reps,
                                              "best behaviour (evaluation " + std::to_string(best.evaluation) +
                                                  ", experiment 1)"))
        replays.push_back(std::move(*optimized));
      if (replays.size() == 2) {
        writeReplay(replays[0], run_dir / "initial.replay.json");
        writeReplay(replays[1], run_dir / "best.replay.json");
      }
    }
    writeRunReport(run_dir, replays);
  } catch (const std::exception& e) {
    log << "note: report.html not written: " << e.what() << '\n';
  }
}

OptimizeOutcome OptimizeJob::run(const fs::path& run_dir, std::ostream& log, const RunOptions& options) {
  // The executor first: on an MPI worker rank, open() serves evaluations until the controller
  // is done, and such a process must touch no file of the run.
  problem_->setRunDirectory(run_dir);
  executor_instance_->open([&](std::size_t index) { return problem_->makeWorker(index); });
  if (!executor_instance_->isController()) return {run_dir, 0, false, 0, "served evaluations", false};

  RunRecorder recorder = options.resume ? RunRecorder::resume(run_dir, problem_->space())
                                        : RunRecorder(run_dir, problem_->space());
  if (!options.resume) writeRunInputs(run_dir, inputs_);
  else if (!checkRunInputs(run_dir, inputs_, budget_given_ ? "budget." : ""))
    log << "note: " << (run_dir / "inputs.json").string()
        << " is missing (a run of an older SkillForge): its config, files and plugins cannot be checked\n";
  const auto started = std::chrono::steady_clock::now();

  nlohmann::ordered_json summary = {
      {"skillforge_sdk", SKILLFORGE_SDK_VERSION_STRING},
      {"config", fs::absolute(config_file_).lexically_normal().string()},
      {"name", name_},
      {"seed", seed_},
      {"algorithm", pluginJson(algorithm_)},
      {"executor", pluginJson(executor_)},
      {"problem", problem_->describe()},
      {"budget", {{"evaluations", max_evaluations_}, {"iterations", max_iterations_}}},
  };
  std::string stop_reason;
  std::uint64_t iteration = 0;
  double simulated_s = 0;
  Progress progress(log, options.progress_bar, max_iterations_ ? max_iterations_ : max_evaluations_,
                    max_iterations_ ? "iteration" : "evaluation");

  auto finish = [&](const std::string& reason) {
    progress.finish();
    summary["problem"] = problem_->describe();
    if (!repetitions_note_.empty()) summary["note"] = repetitions_note_;
    summary["stop_reason"] = reason;
    summary["iterations"] = iteration;
    summary["simulated_time_s"] = simulated_s;
    summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (recorder.best().any) {
      summary["best_behaviour"] = problem_->summarizeBest(recorder.best().result);
      problem_->saveBest(recorder.best().parameters, run_dir);
    }
    recorder.finish(summary, name_ + " (" + algorithm_.plugin->info().name + ", seed " + std::to_string(seed_) + ")");
  };

  try {
    checkRepetitions(log);

    // Replaying the journal: the optimizer asks what it asked before (same seed, same tells), and
    // is told what was measured then; the first iteration the log does not hold completely is
    // evaluated again.
    std::size_t replayed = 0;
    const std::vector<JournalEntry>& journal = recorder.journal();
    bool replaying = options.resume;

    while (true) {
      if (max_evaluations_ && recorder.evaluations() >= max_evaluations_) { stop_reason = "evaluation budget spent"; break; }
      if (max_iterations_ && iteration >= max_iterations_) { stop_reason = "iteration budget spent"; break; }
      if (optimizer_->done()) { stop_reason = "the optimizer is done"; break; }
      if (options.stop && options.stop->load()) { stop_reason = "interrupted"; break; }

      std::vector<ParameterVector> batch = optimizer_->ask();
      bool truncated = false;
      if (max_evaluations_ && recorder.evaluations() + batch.size() > max_evaluations_) {
        batch.resize(max_evaluations_ - recorder.evaluations());
        truncated = true;  // the budget is counted exactly; the partial batch is not told
      }
      const std::uint64_t first_id = recorder.evaluations();
      std::vector<Evaluation> results;
      if (replaying && journal.size() - replayed >= batch.size()) {
        for (std::size_t i = 0; i < batch.size(); ++i) {
          const JournalEntry& e = journal[replayed + i];
          if (e.parameters != batch[i] || e.iteration != iteration || e.evaluation != first_id + i)
            throw InputError((run_dir / "log.csv").string() + ": evaluation " + std::to_string(e.evaluation) +
                             " is not what this config and seed ask now; resume with the config and seed the run "
                             "was started with");
          results.push_back(e.result);
        }
        replayed += batch.size();
      } else {
        if (replaying) {
          recorder.continueAfter(replayed);
          replaying = false;
          log << "resumed after " << replayed << " evaluations (" << iteration << " iterations)\n";
        }
        results = evaluateBatch(batch, first_id);
      }
      std::vector<double> fitness;
      for (std::size_t i = 0; i < batch.size(); ++i) {
        recorder.record(first_id + i, iteration, batch[i], results[i], !replaying);
        simulated_s += results[i].simulated_time_s;
        fitness.push_back(results[i].failure.empty() ? results[i].fitness : -std::numeric_limits<double>::infinity());
      }
      for (const Evaluation& e : results)
        if (e.stop_run) throw InputError(e.failure);  // logged above; the run stops with its files
      if (!truncated) optimizer_->tell(batch, fitness);
      ++iteration;
      progress.update(max_iterations_ ? iteration : recorder.evaluations(), recorder.evaluations(),
                      recorder.best().any, recorder.best().fitness, optimizer_->status());
    }
    if (replaying) recorder.continueAfter(replayed);
    if (validation_experiments_ > 0 && recorder.best().any && stop_reason != "interrupted")
      summary["validation"] = validate(initialPoint(problem_->space()), recorder.best().parameters, log);
    executor_instance_->close();
  } catch (const std::exception& e) {
    finish(std::string("failed: ") + e.what());
    throw;
  }
  finish(stop_reason);
  writeReport(run_dir, recorder.best(), log);
  const BestSoFar& best = recorder.best();
  return {run_dir, recorder.evaluations(), best.any, best.fitness, stop_reason};
}

}  // namespace skillforge::kernel
