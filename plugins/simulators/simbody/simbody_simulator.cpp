// The embedded default simulator: SimSpark's NAO and ball on Simbody, with no server.
//   simulator = { name = "simbody"; mode = "fast"; };   # or "compliant", the reference
#include <cmath>
#include <memory>
#include <sstream>

#include <skillforge/skillforge.hpp>

#include "velocity_stepper.hpp"

namespace {

using namespace skillforge;
using namespace skillforge::simbody;

// SimSpark's perceptors report in its torso and foot frames: x right, y forward, z up.
Vec3 toSimSparkFrame(const Vec3& v) { return {-v.y, v.x, v.z}; }

class SimbodySimulator final : public Simulator {
 public:
  static SettingsSchema schema() {
    return {
        {"mode", Value("fast"),
         "\"fast\": rigid contact, one step per 20 ms cycle (as SimSpark's ODE); "
         "\"compliant\": Simbody's compliant contact forces with small steps, the reference"},
        {"solverIterations", Value(30), "fast mode: Gauss-Seidel sweeps per step", 1, 1000},
        {"compliantStep", Value(0.0005), "compliant mode: integrator step, s (must divide 0.02)", 1e-5, 0.002},
        {"motorTorqueLimit", Value(kMotorTorqueLimit_Nm), "hinge motor torque limit, N m (SimSpark: 10)", 0.1, 1000},
        {"groundFriction", Value(1.0), "friction coefficient of the robot on the floor", 0, 1e6},
        {"groundSoftness", Value(0.0), "fast mode: contact softness (ODE's soft CFM) of the robot on the floor, m/s per N (0 = rigid)", 0, 10},
        {"groundSlip", Value(0.0), "fast mode: force-dependent slip of the robot on the floor, m/s per N (SimSpark: 0.005; 0 = none)", 0, 10},
        {"ballRestitution", Value(0.8), "the ball's bounce above 0.8 m/s (SimSpark: 0.8)", 0, 1},
        {"beamClearance", Value(0.001), "height of the robot's lowest point above the floor after a beam, m", 0, 0.5},
        {"jointNoise", Value(0.0), "sensor noise: joint angle standard deviation, deg (0 = off)", 0, 10},
        {"gyroNoise", Value(0.0), "sensor noise: gyroscope standard deviation, deg/s (0 = off)", 0, 100},
        {"beamNoise", Value(0.0), "beam noise: position standard deviation, m (0 = off)", 0, 1},
        {"beamAngleNoise", Value(0.0), "beam noise: heading standard deviation, deg (0 = off)", 0, 45},
        {"latency", Value(0),
         "cycles a command waits: 1 as on rcssserver3d (a step moves with the command of the step before, so a "
         "command answering a percept first shows in the percept two steps on); 0: none",
         0, 1},
    };
  }

  // What the constructor would refuse, without building the model.
  static void checkSettings(const Settings& s) {
    const Value& mode = s.at("mode");
    if (mode.asString() == "compliant") {
      const Value& step = s.at("compliantStep");
      const double per_cycle = kAgentCycle_s / step.asFloat();
      if (std::abs(per_cycle - std::round(per_cycle)) > 1e-6)
        throw InputError(step.where.describe() + ": 'compliantStep' = " + std::to_string(step.asFloat()) +
                         " does not divide the 0.02 s agent cycle; use e.g. 0.001 or 0.0005");
    } else if (mode.asString() != "fast") {
      throw InputError(mode.where.describe() + ": 'mode' must be \"fast\" or \"compliant\", not \"" +
                       mode.asString() + "\"");
    }
  }

  explicit SimbodySimulator(const SimulatorContext& context)
      : joint_noise_(context.settings.real("jointNoise")),
        gyro_noise_(context.settings.real("gyroNoise")),
        beam_noise_(context.settings.real("beamNoise")),
        beam_angle_noise_(context.settings.real("beamAngleNoise")),
        clearance_(context.settings.real("beamClearance")),
        late_commands_(context.settings.integer("latency") > 0),
        random_(context.seed) {
    const Settings& s = context.settings;
    VelocityStepperParams params;
    params.iterations = static_cast<int>(s.integer("solverIterations"));
    params.motor_torque_limit_Nm = s.real("motorTorqueLimit");
    params.ground_friction = s.real("groundFriction");
    params.ground_slip = s.real("groundSlip");
    params.ground_softness = s.real("groundSoftness");
    params.ball_restitution = s.real("ballRestitution");
    checkSettings(s);
    if (s.text("mode") == "compliant") {
      params.compliant_contact = true;
      params.compliant_step_s = s.real("compliantStep");
    }
    stepper_ = std::make_unique<VelocityStepper>(params);
    reset(context.seed);
  }

  void reset(std::uint64_t experiment_seed) override {
    random_ = Random(experiment_seed);
    stepper_->state() = stepper_->nao().defaultState();
    stepper_->changed();
    perceive();
    waiting_ = JointVelocities{};
  }

  void beamAgent(double x_m, double y_m, double heading_deg) override {
    if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(heading_deg) ||
        std::abs(x_m) > kFieldHalfLength_m || std::abs(y_m) > kFieldHalfWidth_m) {
      std::ostringstream out;
      out << "cannot beam the agent to (" << x_m << ", " << y_m << "): outside the 30 x 20 m field";
      throw RuntimeError(out.str());
    }
    if (beam_noise_ > 0) x_m += random_.normal(0, beam_noise_), y_m += random_.normal(0, beam_noise_);
    if (beam_angle_noise_ > 0) heading_deg += random_.normal(0, beam_angle_noise_);
    const NaoSystem& nao = stepper_->nao();
    nao.system.realize(stepper_->state(), SimTK::Stage::Position);
    nao.beam(stepper_->state(), x_m, y_m, heading_deg, clearance_);
    stepper_->changed();
    perceive();
  }

  void placeBall(const Vec3& position_m, const Vec3& velocity_m_s) override {
    for (double v : {position_m.x, position_m.y, position_m.z, velocity_m_s.x, velocity_m_s.y, velocity_m_s.z})
      if (!std::isfinite(v)) throw RuntimeError("cannot place the ball: a coordinate is not a number");
    stepper_->nao().placeBall(stepper_->state(), position_m, velocity_m_s);
    stepper_->changed();
  }

  const Perception& step(const JointVelocities& command) override {
    JointVelocities clamped{};
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (!std::isfinite(command[j]))
        throw RuntimeError("the speed command for joint " + std::string(kJoints[j].name) +
                           " is not a number");
      clamped[j] = std::clamp(command[j], -kJointSpeedLimit_rad_s, kJointSpeedLimit_rad_s);
    }
    // With the server's latency the command acts a step later: its beam is a step of its own,
    // this one's is instantaneous, so a command answering the percept after a beam acts in the
    // second step after it, as there.
    if (late_commands_) std::swap(clamped, waiting_);
    stepper_->cycle(clamped, kAgentCycle_s);
    checkDiverged();
    perceive();
    return perception_;
  }

  const Perception& perception() const override { return perception_; }

  std::vector<BodyModel> bodyModels() const override { return stepper_->nao().bodyModels(); }
  std::vector<Pose> bodyPoses() const override { return stepper_->nao().bodyPoses(stepper_->state()); }

  GroundTruth groundTruth() const override {
    stepper_->nao().system.realize(stepper_->state(), SimTK::Stage::Velocity);  // after a placeBall()
    return stepper_->nao().groundTruth(stepper_->state());
  }

 private:
  void checkDiverged() const {
    const SimTK::State& state = stepper_->state();
    const SimTK::Vector& q = state.getQ();
    const SimTK::Vector& u = state.getU();
    double fastest = 0;
    for (int k = 0; k < u.size(); ++k) {
      if (!std::isfinite(u[k])) fastest = SimTK::Infinity;
      else fastest = std::max(fastest, std::abs(u[k]));
    }
    bool finite = true;
    for (int k = 0; k < q.size(); ++k) finite = finite && std::isfinite(q[k]);
    if (!finite || fastest > kDivergedSpeed) {
      std::ostringstream out;
      out << "the simulation diverged at t = " << state.getTime() << " s ("
          << (finite ? "a body moved faster than " + std::to_string(int(kDivergedSpeed)) + " m/s or rad/s"
                     : std::string("a position became NaN"))
          << "); this experiment is failed";
      throw RuntimeError(out.str());
    }
  }

  void perceive() {
    const NaoSystem& nao = stepper_->nao();
    const SimTK::State& state = stepper_->state();
    nao.system.realize(state, SimTK::Stage::Velocity);
    perception_.time_s = state.getTime();
    perception_.joint_angle_deg = nao.jointAngles_deg(state);
    const SimTK::Rotation& R = nao.bodies[0].getBodyRotation(state);
    const SimTK::Vec3 omega = ~R * nao.bodies[0].getBodyAngularVelocity(state) * (180 / SimTK::Pi);
    perception_.gyro_deg_s = toSimSparkFrame(fromSimTK(omega));
    const SimTK::Vec3 specific_force = ~R * (stepper_->readings().torso_acceleration_m_s2 + SimTK::Vec3(0, 0, kGravity_m_s2));
    perception_.accel_m_s2 = toSimSparkFrame(fromSimTK(specific_force));
    const CycleReadings& r = stepper_->readings();
    perception_.left_foot = footInSimSparkFrame(r.left_foot);
    perception_.right_foot = footInSimSparkFrame(r.right_foot);
    if (joint_noise_ > 0)
      for (double& angle : perception_.joint_angle_deg) angle += random_.normal(0, joint_noise_);
    if (gyro_noise_ > 0)
      for (double* g : {&perception_.gyro_deg_s.x, &perception_.gyro_deg_s.y, &perception_.gyro_deg_s.z})
        *g += random_.normal(0, gyro_noise_);
  }

  static FootPressure footInSimSparkFrame(FootPressure foot) {
    foot.point_m = toSimSparkFrame(foot.point_m);
    foot.force_n = toSimSparkFrame(foot.force_n);
    return foot;
  }

  static constexpr double kDivergedSpeed = 500;
  double joint_noise_, gyro_noise_, beam_noise_, beam_angle_noise_, clearance_;
  bool late_commands_;
  JointVelocities waiting_{};  // with latency: the command the next step moves with
  Random random_;
  std::unique_ptr<VelocityStepper> stepper_;
  Perception perception_;
};

}  // namespace

SKILLFORGE_SIMULATOR_PLUGIN(SimbodySimulator, "simbody", "0.1.0",
                            "SimSpark's NAO and ball on embedded Simbody physics (fast or compliant mode)")
