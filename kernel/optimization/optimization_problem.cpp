#include "optimization/optimization_problem.hpp"

#include <cmath>
#include <fstream>
#include <map>

#include "report/replay_recorder.hpp"
#include "skillforge/error.hpp"
#include "skillforge/random.hpp"

namespace skillforge::kernel {
namespace {

class BenchmarkWorker final : public Worker {
 public:
  BenchmarkWorker(const BenchmarkProblem& problem, std::uint64_t noise_seed)
      : problem_(problem), noise_seed_(noise_seed) {}
  Evaluation evaluate(const ParameterVector& x, std::uint64_t id) override {
    Evaluation e;
    const double observed = problem_.observe(x, noise_seed_, id);
    e.fitness = -observed;
    e.data = {{"f", problem_.value(x)}, {"f_observed", observed}};
    return e;
  }

 private:
  const BenchmarkProblem& problem_;
  std::uint64_t noise_seed_;
};

// Experiment k's noise seed from the run's and the work item's.
std::uint64_t itemSeed(std::uint64_t run_seed, std::uint64_t item) {
  return splitMix64(run_seed ^ (kSplitMix64Increment * (item + 1)));
}

std::vector<std::pair<std::string, double>> flatten(const ExperimentOutcome& d) {
  return {
      {"behaviour_duration_s", d.behaviour_duration_s},
      {"fell", d.fell ? 1.0 : 0.0},
      {"ball_displacement_x_m", d.ball_displacement_m.x},
      {"ball_displacement_y_m", d.ball_displacement_m.y},
      {"ball_distance_m", std::hypot(d.ball_displacement_m.x, d.ball_displacement_m.y)},
      {"agent_displacement_x_m", d.agent_displacement_m.x},
      {"agent_displacement_y_m", d.agent_displacement_m.y},
      {"agent_final_orientation_deg", d.agent_final_orientation_deg},
      {"agent_turn_deg", d.agent_turn_deg},
      {"max_tilt_deg", d.max_tilt_deg},
      {"stabilization_time_s", d.stabilization_time_s},
      {"simulation_time_s", d.simulation_time_s},
  };
}

class BehaviourWorker final : public Worker {
 public:
  BehaviourWorker(const ExperimentSetup& setup, std::unique_ptr<Objective> objective, std::uint64_t noise_seed)
      : setup_(setup), simulator_(setup.makeSimulator(noise_seed)), objective_(std::move(objective)),
        noise_seed_(noise_seed) {}
  Evaluation evaluate(const ParameterVector& x, std::uint64_t id) override {
    const ExperimentOutcome data = setup_.run(*simulator_, x, itemSeed(noise_seed_, id), {}, id);
    Evaluation e;
    e.data = flatten(data);
    e.simulated_time_s = data.simulation_time_s;
    if (!data.failure.empty()) {
      e.failure = data.failure;
      return e;
    }
    try {
      e.fitness = objective_->score(data);
    } catch (const InputError& error) {  // logged with the experiment, then the run stops
      e.failure = error.what();
      e.stop_run = true;
    }
    return e;
  }

 private:
  const ExperimentSetup& setup_;
  std::unique_ptr<Simulator> simulator_;
  std::unique_ptr<Objective> objective_;
  std::uint64_t noise_seed_;
};

}  // namespace

Evaluation combineRepetitions(const std::vector<Evaluation>& reps) {
  if (reps.size() == 1) return reps.front();
  Evaluation out;
  double sum = 0, sum_sq = 0;
  for (const Evaluation& e : reps) {
    if (!e.failure.empty() && out.failure.empty()) out.failure = e.failure;
    out.stop_run = out.stop_run || e.stop_run;
    out.simulated_time_s += e.simulated_time_s;
    sum += e.fitness;
    sum_sq += e.fitness * e.fitness;
  }
  const double n = static_cast<double>(reps.size());
  out.fitness = sum / n;
  // Means first, in the first repetition's order, then the spread, then each repetition's data.
  for (std::size_t k = 0; k < reps.front().data.size(); ++k) {
    double mean = 0;
    for (const Evaluation& e : reps) mean += k < e.data.size() ? e.data[k].second : 0.0;
    out.data.emplace_back(reps.front().data[k].first, mean / n);
  }
  out.data.emplace_back("fitness_std", std::sqrt(std::max(0.0, sum_sq / n - out.fitness * out.fitness)));
  for (std::size_t r = 0; r < reps.size(); ++r) {
    out.data.emplace_back("exp" + std::to_string(r) + ".fitness", reps[r].fitness);
    for (const auto& [name, value] : reps[r].data) out.data.emplace_back("exp" + std::to_string(r) + "." + name, value);
  }
  return out;
}

BenchmarkOptimization::BenchmarkOptimization(const Settings& problem, std::uint64_t noise_seed)
    : problem_(problem), noise_seed_(noise_seed) {}

std::unique_ptr<Worker> BenchmarkOptimization::makeWorker(std::size_t) const {
  return std::make_unique<BenchmarkWorker>(problem_, noise_seed_);
}

nlohmann::ordered_json BenchmarkOptimization::describe() const {
  return {{"function", problem_.function()},
          {"dimension", problem_.space().size()},
          {"noise_sigma", problem_.noiseSigma()}};
}

BehaviourOptimization::BehaviourOptimization(std::unique_ptr<ExperimentSetup> setup, ObjectiveFactory objective,
                                             std::uint64_t noise_seed)
    : setup_(std::move(setup)), objective_(std::move(objective)), noise_seed_(noise_seed),
      repetitions_(setup_->experimentsPerEvaluation()) {
  if (setup_->behaviour().parameters().empty())
    throw InputError(setup_->behaviourFile().string() +
                     ": nothing to optimize: the behaviour's selection (slots, joints, fixed) leaves no parameter");
}

std::unique_ptr<Worker> BehaviourOptimization::makeWorker(std::size_t) const {
  return std::make_unique<BehaviourWorker>(*setup_, objective_(), noise_seed_);
}

nlohmann::ordered_json BehaviourOptimization::describe() const {
  return {{"behaviour", setup_->behaviour().behaviourName()},
          {"file", std::filesystem::absolute(setup_->behaviourFile()).lexically_normal().string()},
          {"skill_model", setup_->skillPlugin().plugin->info().name},
          {"simulator", setup_->simulatorPlugin().plugin->info().name},
          {"parameters", setup_->behaviour().parameters().size()},
          {"experiments_per_evaluation", repetitions_}};
}

void BehaviourOptimization::saveBest(const ParameterVector& best, const std::filesystem::path& run_dir) const {
  std::ofstream(run_dir / "best.xml") << setup_->behaviour().toXml(best);
}

nlohmann::ordered_json BehaviourOptimization::summarizeBest(const Evaluation& best) const {
  std::map<std::string, double> mean;
  for (const auto& [name, value] : best.data) mean.emplace(name, value);
  auto get = [&](const char* key) { return mean.count(key) ? mean[key] : 0.0; };
  return {{"ball_distance_m", get("ball_distance_m")},
          {"ball_displacement_m", {{"x", get("ball_displacement_x_m")}, {"y", get("ball_displacement_y_m")}}},
          {"behaviour_duration_s", get("behaviour_duration_s")},
          {"fell_fraction", get("fell")}};
}

std::optional<Replay> BehaviourOptimization::replayOf(const ParameterVector& x, std::uint64_t item,
                                                     const std::string& title) const {
  if (!replay_simulator_) replay_simulator_ = setup_->makeSimulator(noise_seed_);
  ReplayRecorder recorder(title);
  setup_->run(*replay_simulator_, x, itemSeed(noise_seed_, item), recorder.observer(), item);
  return recorder.replay();
}

}  // namespace skillforge::kernel
