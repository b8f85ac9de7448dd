// The official server's twin: rcssserver3d's soccer physics (server_world.hpp) without the
// server, stepped by the same engine, ODE 0.16 (Debian's libode, as the server links it). It
// answers as the simspark simulator does on a fresh server: the server's latency (a command
// sent in reply to percept k first shows in percept k + 2), its 2-decimal percepts, the
// monitor's 6-digit ground truth, the trainer's moves; each experiment on a fresh world.
//   simulator = { name = "ode"; };
#include <cmath>
#include <memory>
#include <sstream>

#include <skillforge/skillforge.hpp>

#include "nao_model.hpp"
#include "server_world.hpp"

namespace {

using namespace skillforge;
using namespace skillforge::ode_twin;

constexpr double kBeamHeight_m = 0.4;  // as the simspark simulator's trainer move

class OdeInit {  // ODE's global state, once per process, before any world
 public:
  OdeInit() { dInitODE2(0); }
  ~OdeInit() { dCloseODE(); }
};

class OdeSimulator final : public Simulator {
 public:
  static SettingsSchema schema() {
    return {
        {"beamNoise", Value(0.0), "beam noise: position standard deviation, m (0 = off; as the simspark simulator's)", 0, 1},
        {"beamAngleNoise", Value(0.0), "beam noise: heading standard deviation, deg (0 = off)", 0, 45},
    };
  }

  explicit OdeSimulator(const SimulatorContext& c)
      : beam_noise_(c.settings.real("beamNoise")), beam_angle_noise_(c.settings.real("beamAngleNoise")), random_(c.seed) {
    static OdeInit ode;
    reset(c.seed);
  }

  void reset(std::uint64_t experiment_seed) override {
    random_ = Random(experiment_seed);
    world_ = std::make_unique<ServerWorld>();  // a fresh server, as the simspark simulator's reset
    cycles_ = 0;
    previous_ball_.reset();
    observe();
  }

  void beamAgent(double x_m, double y_m, double heading_deg) override {
    if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(heading_deg))
      throw RuntimeError("cannot beam the agent to a position that is not a number");
    if (beam_noise_ > 0) x_m += random_.normal(0, beam_noise_), y_m += random_.normal(0, beam_noise_);
    if (beam_angle_noise_ > 0) heading_deg += random_.normal(0, beam_angle_noise_);
    world_->moveAgent(x_m, y_m, kBeamHeight_m, heading_deg - 90);  // the trainer's rot 0 faces +y
    cycle(JointVelocities{});
  }

  void placeBall(const Vec3& position_m, const Vec3& velocity_m_s) override {
    for (double v : {position_m.x, position_m.y, position_m.z, velocity_m_s.x, velocity_m_s.y, velocity_m_s.z})
      if (!std::isfinite(v)) throw RuntimeError("cannot place the ball: a coordinate is not a number");
    world_->moveBall(position_m, velocity_m_s);
    previous_ball_.reset();  // no velocity across the jump: the next cycle's is the ball's own
    cycle(JointVelocities{});
  }

  const Perception& step(const JointVelocities& command) override {
    for (std::size_t j = 0; j < kJointCount; ++j)
      if (!std::isfinite(command[j]))
        throw RuntimeError("the speed command for joint " + std::string(kJoints[j].name) + " is not a number");
    cycle(command);
    return perception_;
  }
  const Perception& perception() const override { return perception_; }
  GroundTruth groundTruth() const override { return truth_; }

  std::vector<BodyModel> bodyModels() const override {
    static const char* const order[] = {"torso", "neck", "head", "rshoulder", "rupperarm", "relbow", "rlowerarm", "lshoulder",
                                        "lupperarm", "lelbow", "llowerarm", "rhip1", "rhip2", "rthigh", "rshank", "rankle",
                                        "rfoot", "lhip1", "lhip2", "lthigh", "lshank", "lankle", "lfoot"};
    const std::vector<BodyModel> nao = nao::naoBodyModels();
    std::vector<BodyModel> out;
    for (const char* name : order) out.push_back(nao[nao::bodyNamed(name)]);
    return out;
  }
  std::vector<Pose> bodyPoses() const override { return world_->bodyPoses(); }

 private:
  void cycle(const JointVelocities& command) {
    world_->cycle(command);
    ++cycles_;
    if (!world_->finite()) {
      std::ostringstream out;
      out << "the simulation diverged at t = " << cycles_ * kAgentCycle_s << " s (a body left the field or moved faster "
          << "than 1000 m/s); this experiment is failed";
      throw RuntimeError(out.str());
    }
    observe();
  }

  // As the simspark simulator reads them: the percept received, its time counted; the ground
  // truth of the monitor, the ball's velocity from its last two positions.
  void observe() {
    perception_ = world_->percept();
    perception_.time_s = static_cast<double>(cycles_) * kAgentCycle_s;
    const GroundTruth t = world_->groundTruth();
    const Vec3 b = t.ball_position_m;
    truth_ = t;
    truth_.ball_velocity_m_s = previous_ball_ ? Vec3{(b.x - previous_ball_->x) / kAgentCycle_s,
                                                     (b.y - previous_ball_->y) / kAgentCycle_s,
                                                     (b.z - previous_ball_->z) / kAgentCycle_s}
                                              : Vec3{};
    previous_ball_ = b;
  }

  double beam_noise_, beam_angle_noise_;
  Random random_;
  std::unique_ptr<ServerWorld> world_;
  std::uint64_t cycles_ = 0;
  Perception perception_;
  GroundTruth truth_;
  std::optional<Vec3> previous_ball_;
};

}  // namespace

SKILLFORGE_SIMULATOR_PLUGIN(OdeSimulator, "ode", "0.1.0",
                            "The official server's twin: rcssserver3d's NAO, ball and field on its own engine, ODE 0.16, without the server")
