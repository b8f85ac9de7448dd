#include "optimize_job.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "config_file.hpp"
#include "plugin_objects.hpp"
#include "run_recorder.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;
namespace {

// Independent streams for the optimizer and the evaluation noise, from one run seed.
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class BenchmarkWorker final : public Worker {
 public:
  BenchmarkWorker(const BenchmarkProblem& problem, std::uint64_t noise_seed)
      : problem_(problem), noise_seed_(noise_seed) {}
  Evaluation evaluate(const ParameterVector& x, std::uint64_t evaluation_id) override {
    Evaluation e;
    const double observed = problem_.observe(x, noise_seed_, evaluation_id);
    e.fitness = -observed;
    e.data = {{"f", problem_.value(x)}, {"f_observed", observed}};
    return e;
  }

 private:
  const BenchmarkProblem& problem_;
  std::uint64_t noise_seed_;
};

nlohmann::ordered_json settingsJson(const Value& v) {
  switch (v.type()) {
    case Value::Type::Bool: return v.asBool();
    case Value::Type::Int: return v.asInt();
    case Value::Type::Float: return v.asFloat();
    case Value::Type::String: return v.asString();
    case Value::Type::List: {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const auto& item : v.items()) out.push_back(settingsJson(item));
      return out;
    }
    case Value::Type::Group: {
      nlohmann::ordered_json out = nlohmann::ordered_json::object();
      for (const auto& [key, value] : v.members()) out[key] = settingsJson(value);
      return out;
    }
  }
  return nullptr;
}

nlohmann::ordered_json pluginJson(const SelectedPlugin& selected) {
  const PluginInfo& info = selected.plugin->info();
  return {{"name", info.name}, {"version", info.version}, {"settings", settingsJson(selected.settings)}};
}

}  // namespace

SettingsSchema OptimizeJob::schema() {
  return {
      {"name", Value("optimization"), "names the run (its folder under `output`)"},
      {"seed", Value(1), "the run's seed: the same seed repeats the run exactly", 0},
      {"output", Value("runs"), "folder for run directories (relative to the working directory)"},
      listSetting("plugins", Value::Type::String, {},
                  "plugin files to load besides the search path (relative to this config)"),
      requiredSetting("problem", Value::group(), "what to optimize: a benchmark function group"),
      requiredSetting("algorithm", Value::group(), "the optimizer: { name = \"...\"; its settings }"),
      {"executor", Value::group(), "how batches are evaluated: { name = \"serial\"; ... }"},
      {"budget", Value::group(), "{ evaluations = N; iterations = M; } (0 = no limit)"},
  };
}

OptimizeJob::~OptimizeJob() = default;

OptimizeJob::OptimizeJob(const fs::path& config_file, PluginRegistry& registry,
                         const OptimizeOverrides& overrides)
    : config_file_(config_file) {
  const Settings given = readConfigFile(config_file);
  const Settings config = applySchema(given, schema(), "an optimize config");

  name_ = config.text("name");
  seed_ = overrides.seed ? *overrides.seed : static_cast<std::uint64_t>(config.integer("seed"));
  output_ = config.text("output");
  for (const Value& file : config.at("plugins").items()) registry.addFile(file);

  const SettingsSchema budget_schema = {
      {"evaluations", Value(1000), "stop after this many evaluations (0 = no limit)", 0},
      {"iterations", Value(0), "stop after this many ask/tell rounds (0 = no limit)", 0},
  };
  const Settings budget = applySchema(config.at("budget"), budget_schema, "the budget");
  max_evaluations_ = static_cast<std::uint64_t>(budget.integer("evaluations"));
  max_iterations_ = static_cast<std::uint64_t>(budget.integer("iterations"));
  if (max_evaluations_ == 0 && max_iterations_ == 0)
    throw InputError(config.at("budget").where.describe() +
                     ": the budget has no limit; set budget.evaluations or budget.iterations");

  problem_ = std::make_unique<BenchmarkProblem>(
      applySchema(config.at("problem"), BenchmarkProblem::schema(), "the benchmark problem"));

  algorithm_ = selectPlugin(registry, PluginKind::Optimizer, config.at("algorithm"));
  Value executor_group = config.at("executor");
  if (!executor_group.find("name")) executor_group.set("name", Value("serial"));
  executor_ = selectPlugin(registry, PluginKind::Executor, executor_group);

  optimizer_ = makeOptimizer(*algorithm_.plugin,
                             OptimizerContext{algorithm_.settings, problem_->space(), deriveSeed(seed_, 0)});
  executor_instance_ = makeExecutor(*executor_.plugin, ExecutorContext{executor_.settings});
}

fs::path OptimizeJob::defaultRunDirectory() const {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  return fs::path(output_) / name_ / ("seed" + std::to_string(seed_) + "-" + stamp);
}

OptimizeOutcome OptimizeJob::run(const fs::path& run_dir, std::ostream& log, const std::atomic<bool>* stop) {
  RunRecorder recorder(run_dir, problem_->space());
  const auto started = std::chrono::steady_clock::now();
  const std::uint64_t noise_seed = deriveSeed(seed_, 1);

  nlohmann::ordered_json summary = {
      {"skillforge_sdk", SKILLFORGE_SDK_VERSION_STRING},
      {"config", fs::absolute(config_file_).lexically_normal().string()},
      {"name", name_},
      {"seed", seed_},
      {"algorithm", pluginJson(algorithm_)},
      {"executor", pluginJson(executor_)},
      {"problem", {{"function", problem_->function()},
                   {"dimension", problem_->space().size()},
                   {"noise_sigma", problem_->noiseSigma()}}},
      {"budget", {{"evaluations", max_evaluations_}, {"iterations", max_iterations_}}},
  };
  std::string stop_reason;
  std::uint64_t iteration = 0;
  const std::uint64_t report_every = std::max<std::uint64_t>(1, max_evaluations_ / 20);
  std::uint64_t next_report = report_every;

  auto finish = [&](const std::string& reason) {
    summary["stop_reason"] = reason;
    summary["iterations"] = iteration;
    summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    recorder.finish(summary, name_ + " (" + algorithm_.plugin->info().name + ", seed " + std::to_string(seed_) + ")");
  };

  try {
    executor_instance_->open([&](std::size_t) -> std::unique_ptr<Worker> {
      return std::make_unique<BenchmarkWorker>(*problem_, noise_seed);
    });
    if (!executor_instance_->isController()) return {run_dir, 0, false, 0, "served evaluations"};

    while (true) {
      if (max_evaluations_ && recorder.evaluations() >= max_evaluations_) { stop_reason = "evaluation budget spent"; break; }
      if (max_iterations_ && iteration >= max_iterations_) { stop_reason = "iteration budget spent"; break; }
      if (optimizer_->done()) { stop_reason = "the optimizer is done"; break; }
      if (stop && stop->load()) { stop_reason = "interrupted"; break; }

      std::vector<ParameterVector> batch = optimizer_->ask();
      bool truncated = false;
      if (max_evaluations_ && recorder.evaluations() + batch.size() > max_evaluations_) {
        batch.resize(max_evaluations_ - recorder.evaluations());
        truncated = true;  // the budget is counted exactly; the partial batch is not told
      }
      const std::uint64_t first_id = recorder.evaluations();
      const std::vector<Evaluation> results = executor_instance_->evaluate(batch, first_id);
      std::vector<double> fitness;
      for (std::size_t i = 0; i < batch.size(); ++i) {
        recorder.record(first_id + i, iteration, batch[i], results[i]);
        fitness.push_back(results[i].failure.empty() ? results[i].fitness
                                                     : -std::numeric_limits<double>::infinity());
      }
      if (!truncated) optimizer_->tell(batch, fitness);
      ++iteration;

      if (recorder.evaluations() >= next_report || truncated) {
        next_report = recorder.evaluations() + report_every;
        log << "iteration " << iteration << "  evaluations " << recorder.evaluations();
        if (max_evaluations_) log << '/' << max_evaluations_;
        if (recorder.best().any) log << "  best fitness " << recorder.best().fitness;
        const std::string status = optimizer_->status();
        if (!status.empty()) log << "  " << status;
        log << '\n';
      }
    }
    executor_instance_->close();
  } catch (const std::exception& e) {
    finish(std::string("failed: ") + e.what());
    throw;
  }
  finish(stop_reason);
  const BestSoFar& best = recorder.best();
  return {run_dir, recorder.evaluations(), best.any, best.fitness, stop_reason};
}

}  // namespace skillforge::kernel
