#include "core/plugin_objects.hpp"

#include <cmath>
#include <sstream>

#include "core/plugin_call.hpp"

namespace skillforge::kernel {
namespace {

class CheckedOptimizer final : public Optimizer {
 public:
  CheckedOptimizer(std::shared_ptr<Optimizer> inner, std::string who, const SearchSpace& space)
      : inner_(std::move(inner)), who_(std::move(who)), space_(space) {}

  std::vector<ParameterVector> ask() override {
    auto batch = callPlugin(who_, "ask", [&] { return inner_->ask(); });
    if (batch.empty()) throw RuntimeError(who_ + ": ask() returned no candidates");
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const ParameterVector& x = batch[k];
      if (x.size() != space_.size())
        throw RuntimeError(who_ + ": ask() returned a candidate of " + std::to_string(x.size()) +
                           " values for a problem of " + std::to_string(space_.size()) + " parameters");
      for (std::size_t i = 0; i < x.size(); ++i) {
        const auto& p = space_[i];
        const double slack = 1e-9 * std::max(1.0, p.upper - p.lower);
        if (!std::isfinite(x[i]) || x[i] < p.lower - slack || x[i] > p.upper + slack) {
          std::ostringstream out;
          out << who_ << ": ask() returned " << x[i] << " for '" << p.name << "', outside its bounds ["
              << p.lower << ", " << p.upper << "]";
          throw RuntimeError(out.str());
        }
      }
    }
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    callPlugin(who_, "tell", [&] { inner_->tell(candidates, fitness); });
  }
  bool done() const override { return callPlugin(who_, "done", [&] { return inner_->done(); }); }
  std::string status() const override {
    return callPlugin(who_, "status", [&] { return inner_->status(); });
  }

 private:
  std::shared_ptr<Optimizer> inner_;
  std::string who_;
  SearchSpace space_;
};

class CheckedExecutor final : public Executor {
 public:
  CheckedExecutor(std::shared_ptr<Executor> inner, std::string who)
      : inner_(std::move(inner)), who_(std::move(who)) {}

  void open(const WorkerFactory& make_worker) override {
    callPlugin(who_, "open", [&] { inner_->open(make_worker); });
  }
  bool isController() const override {
    return callPlugin(who_, "isController", [&] { return inner_->isController(); });
  }
  std::vector<Evaluation> evaluate(const std::vector<ParameterVector>& batch, std::uint64_t first_id) override {
    // Workers are kernel code: their SkillForge errors pass through as they are.
    std::vector<Evaluation> out;
    try {
      out = inner_->evaluate(batch, first_id);
    } catch (const InputError&) {
      throw;
    } catch (const RuntimeError&) {
      throw;
    } catch (const std::exception& e) {
      throw RuntimeError(who_ + " failed in evaluate(): " + e.what());
    }
    if (out.size() != batch.size())
      throw RuntimeError(who_ + ": evaluate() returned " + std::to_string(out.size()) +
                         " evaluations for " + std::to_string(batch.size()) + " candidates");
    return out;
  }
  void close() override {
    callPlugin(who_, "close", [&] { inner_->close(); });
  }

 private:
  std::shared_ptr<Executor> inner_;
  std::string who_;
};

class CheckedSkill final : public Skill {
 public:
  CheckedSkill(std::unique_ptr<Skill> inner, std::string who, std::shared_ptr<const void> library)
      : inner_(std::move(inner)), who_(std::move(who)), library_(std::move(library)) {}
  ~CheckedSkill() override { inner_.reset(); }  // before the library it came from

  std::string name() const override { return callPlugin(who_, "name", [&] { return inner_->name(); }); }
  void start(const Perception& now) override { callPlugin(who_, "start", [&] { inner_->start(now); }); }
  JointTargets execute(const Perception& now) override {
    return callPlugin(who_, "execute", [&] { return inner_->execute(now); });
  }
  bool finished() const override { return callPlugin(who_, "finished", [&] { return inner_->finished(); }); }
  void stop() override { callPlugin(who_, "stop", [&] { inner_->stop(); }); }

 private:
  std::unique_ptr<Skill> inner_;
  std::string who_;
  std::shared_ptr<const void> library_;
};

class CheckedSkillModel final : public SkillModel {
 public:
  CheckedSkillModel(std::shared_ptr<SkillModel> inner, std::string who, std::shared_ptr<const void> library)
      : inner_(std::move(inner)), who_(std::move(who)), library_(std::move(library)) {}

  std::string behaviourName() const override {
    return callPlugin(who_, "behaviourName", [&] { return inner_->behaviourName(); });
  }
  const SearchSpace& parameters() const override {
    return callPlugin(who_, "parameters", [&]() -> const SearchSpace& { return inner_->parameters(); });
  }
  std::unique_ptr<Skill> build(const ParameterVector& values) const override {
    checkSize(values);
    auto skill = callPlugin(who_, "build", [&] { return inner_->build(values); });
    if (!skill) throw RuntimeError(who_ + ": build() returned no skill");
    return std::make_unique<CheckedSkill>(std::move(skill), who_, library_);
  }
  std::string toXml(const ParameterVector& values) const override {
    checkSize(values);
    return callPlugin(who_, "toXml", [&] { return inner_->toXml(values); });
  }

 private:
  void checkSize(const ParameterVector& values) const {
    if (values.size() != parameters().size())
      throw RuntimeError(who_ + ": " + std::to_string(values.size()) + " values for a behaviour of " +
                         std::to_string(parameters().size()) + " parameters");
  }
  std::shared_ptr<SkillModel> inner_;
  std::string who_;
  std::shared_ptr<const void> library_;
};

bool finiteVec(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

class CheckedSimulator final : public Simulator {
 public:
  CheckedSimulator(std::shared_ptr<Simulator> inner, std::string who)
      : inner_(std::move(inner)), who_(std::move(who)) {}

  void reset(std::uint64_t seed) override { callPlugin(who_, "reset", [&] { inner_->reset(seed); }); }
  void beamAgent(double x_m, double y_m, double heading_deg) override {
    callPlugin(who_, "beamAgent", [&] { inner_->beamAgent(x_m, y_m, heading_deg); });
  }
  void placeBall(const Vec3& position_m, const Vec3& velocity_m_s) override {
    callPlugin(who_, "placeBall", [&] { inner_->placeBall(position_m, velocity_m_s); });
  }
  // A state that is no number is a simulation that diverged: the experiment fails, saying so,
  // rather than being scored on NaN (which compares false with everything: "not fallen").
  const Perception& step(const JointVelocities& command) override {
    const Perception& p = callPlugin(who_, "step", [&]() -> const Perception& { return inner_->step(command); });
    bool finite = std::isfinite(p.time_s) && finiteVec(p.gyro_deg_s) && finiteVec(p.accel_m_s2);
    for (double a : p.joint_angle_deg) finite = finite && std::isfinite(a);
    if (!finite) throw RuntimeError(who_ + ": the simulation diverged (its perception is not finite after step())");
    return p;
  }
  const Perception& perception() const override {
    return callPlugin(who_, "perception", [&]() -> const Perception& { return inner_->perception(); });
  }
  GroundTruth groundTruth() const override {
    GroundTruth t = callPlugin(who_, "groundTruth", [&] { return inner_->groundTruth(); });
    if (!finiteVec(t.torso_position_m) || !finiteVec(t.torso_up) || !finiteVec(t.ball_position_m) ||
        !std::isfinite(t.torso_heading_deg))
      throw RuntimeError(who_ + ": the simulation diverged (the robot's or the ball's pose is not finite)");
    return t;
  }
  double cycle_s() const override { return callPlugin(who_, "cycle_s", [&] { return inner_->cycle_s(); }); }
  std::vector<BodyModel> bodyModels() const override {
    return callPlugin(who_, "bodyModels", [&] { return inner_->bodyModels(); });
  }
  std::vector<Pose> bodyPoses() const override {
    return callPlugin(who_, "bodyPoses", [&] { return inner_->bodyPoses(); });
  }

 private:
  std::shared_ptr<Simulator> inner_;
  std::string who_;
};

// A search plugin's plan must be a path the problem can check: states from the initial one,
// one action fewer than states.
class CheckedSearchMethod final : public SearchMethod {
 public:
  CheckedSearchMethod(std::shared_ptr<SearchMethod> inner, std::string who) : inner_(std::move(inner)), who_(std::move(who)) {}
  SearchResult solve(SearchProblem& problem, const SearchLimits& limits) override {
    SearchResult r;
    try {
      r = inner_->solve(problem, limits);
    } catch (const InputError&) {
      throw;  // the problem's, not the plugin's
    } catch (const std::exception& e) {
      throw RuntimeError(who_ + " failed in solve(): " + oneLine(e.what()));
    }
    if (r.states.empty() || r.actions.size() + 1 != r.states.size())
      throw RuntimeError(who_ + ": solve() returned " + std::to_string(r.states.size()) + " states for " +
                         std::to_string(r.actions.size()) + " actions; a plan has one state more than actions");
    return r;
  }

 private:
  std::shared_ptr<SearchMethod> inner_;
  std::string who_;
};

class CheckedObjective final : public skillforge::Objective {
 public:
  CheckedObjective(std::shared_ptr<skillforge::Objective> inner, std::string who)
      : inner_(std::move(inner)), who_(std::move(who)) {}
  double score(const ExperimentOutcome& experiment) override {
    const double f = callPlugin(who_, "score", [&] { return inner_->score(experiment); });
    if (!std::isfinite(f))
      throw InputError(who_ + ": score() returned " + std::to_string(f) + "; an objective must return a finite number");
    return f;
  }

 private:
  std::shared_ptr<skillforge::Objective> inner_;
  std::string who_;
};

}  // namespace

std::unique_ptr<skillforge::Objective> makeObjective(const PluginLibrary& plugin, const ObjectiveContext& context) {
  auto made = createFromPlugin<skillforge::Objective>(plugin, "skillforge_create_objective", context);
  return std::make_unique<CheckedObjective>(std::move(made), plugin.label());
}

std::unique_ptr<SearchMethod> makeSearchMethod(const PluginLibrary& plugin, const SearchMethodContext& context) {
  auto made = createFromPlugin<SearchMethod>(plugin, "skillforge_create_search", context);
  return std::make_unique<CheckedSearchMethod>(std::move(made), plugin.label());
}

std::unique_ptr<Simulator> makeSimulator(const PluginLibrary& plugin, const SimulatorContext& context) {
  auto made = createFromPlugin<Simulator>(plugin, "skillforge_create_simulator", context);
  return std::make_unique<CheckedSimulator>(std::move(made), plugin.label());
}

void checkSimulator(const PluginLibrary& plugin, const SimulatorContext& context) {
  using Check = int (*)(const Settings&, FactoryError&) noexcept;
  const auto check = reinterpret_cast<Check>(plugin.symbol("skillforge_check_settings"));
  FactoryError error;
  if (!check || check(context.settings, error) == 0) {
    makeSimulator(plugin, context);
    return;
  }
  if (!error.failed) return;
  const std::string message = plugin.label() + ": " + oneLine(error.message.c_str());
  if (error.bad_input) throw InputError(message);
  throw RuntimeError(message);
}

std::unique_ptr<SkillModel> makeSkillModel(const PluginLibrary& plugin, const SkillModelContext& context) {
  auto made = createFromPlugin<SkillModel>(plugin, "skillforge_create_skill", context);
  return std::make_unique<CheckedSkillModel>(std::move(made), plugin.label(), plugin.keepAlive());
}

std::unique_ptr<Optimizer> makeOptimizer(const PluginLibrary& plugin, const OptimizerContext& context) {
  auto made = createFromPlugin<Optimizer>(plugin, "skillforge_create_optimizer", context);
  return std::make_unique<CheckedOptimizer>(std::move(made), plugin.label(), context.space);
}

std::unique_ptr<Executor> makeExecutor(const PluginLibrary& plugin, const ExecutorContext& context) {
  auto made = createFromPlugin<Executor>(plugin, "skillforge_create_executor", context);
  return std::make_unique<CheckedExecutor>(std::move(made), plugin.label());
}

}  // namespace skillforge::kernel
