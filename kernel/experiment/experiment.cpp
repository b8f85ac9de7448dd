#include "experiment/experiment.hpp"

#include <algorithm>
#include <cmath>

#include "core/config_file.hpp"

namespace skillforge::kernel {
namespace {

constexpr double kStillBallSpeed_m_s = 0.01;

Vec3 minus(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double norm(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

bool gyroStill(const Perception& p, double threshold) {
  return std::abs(p.gyro_deg_s.x) < threshold && std::abs(p.gyro_deg_s.y) < threshold &&
         std::abs(p.gyro_deg_s.z) < threshold;
}

void checkOnField(const Value& list, std::size_t expected, const char* what) {
  if (list.items().size() != expected)
    throw InputError(list.where.describe() + ": '" + list.path + "' must be " + what);
  const double x = list.items()[0].asFloat(), y = list.items()[1].asFloat();
  if (std::abs(x) > kFieldHalfLength_m || std::abs(y) > kFieldHalfWidth_m)
    throw InputError(list.where.describe() + ": '" + list.path + "' = (" + std::to_string(x) + ", " +
                     std::to_string(y) + ") is outside the 30 x 20 m field (|x| <= 15, |y| <= 10)");
}

// Steps the simulator and tells the observer, if any.
class ObservedSimulator {
 public:
  ObservedSimulator(Simulator& sim, const CycleObserver& observer) : sim_(sim), observer_(observer) {}
  void step(const JointVelocities& command) {
    sim_.step(command);
    if (observer_) observer_(sim_, sim_.perception(), sim_.groundTruth(), command);
  }
  void reset(std::uint64_t seed) { sim_.reset(seed); }
  void beamAgent(double x, double y, double heading) { sim_.beamAgent(x, y, heading); }
  void placeBall(const Vec3& p, const Vec3& v) { sim_.placeBall(p, v); }
  const Perception& perception() const { return sim_.perception(); }
  GroundTruth groundTruth() const { return sim_.groundTruth(); }
  double cycle_s() const { return sim_.cycle_s(); }

 private:
  Simulator& sim_;
  const CycleObserver& observer_;
};

SettingSpec leadInSetting() {
  return listSetting(
      "leadIn", Value::Type::List, {},
      "behaviour files, one per experiment in turn (experiment k: item k mod n), run after the wait just before the "
      "behaviour, with no pause: what it takes over from, as a plan chains them (walks; \"\": none; an item may be a "
      "list of files, run in order: a sequence)");
}

}  // namespace

SettingsSchema ExperimentProtocol::schema() {
  return {
      {"numExp", Value(1), "experiments per run (per evaluation, in an optimization)", 1, 1000},
      listSetting("beamAgent", Value::Type::Float, {Value(0.0), Value(0.0), Value(0.0)},
                  "where the agent is beamed: [x, y, heading in deg]"),
      listSetting("beamBall", Value::Type::Float, {},
                  "where the ball is put at the start: [x, y] (empty: where it is)"),
      listSetting("ballVelocity", Value::Type::Float, {},
                  "with beamBall: the ball's velocity as the behaviour starts, [vx, vy] m/s (a pass; empty: at rest)"),
      {"waitBefore", Value(1.0), "seconds to wait after the beam before the behaviour", 0, 60},
      {"useGyroStabilization", Value(false),
       "wait until every gyro axis is inside ]-5, 5[ deg/s instead of waitBefore"},
      {"stabilizationTimeout", Value(3.0), "with useGyroStabilization: give up waiting after this, s", 0.02, 60},
      {"waitAfter", Value(3.0), "seconds to wait after the behaviour before collecting the data", 0, 60},
      {"endWhenStill", Value(true), "end waitAfter early once the ball and the agent are still"},
      {"repeat", Value(1), "runs of the behaviour one after another (a walk of one cycle: how many cycles)", 1, 10000},
      {"endOnFall", Value(false), "end the experiment as soon as the agent falls (a walk: the rest would be wasted)"},
      {"maxBehaviourTime", Value(20.0), "a behaviour still running after this many seconds fails (all its repeats together)", 0.02, 3600},
      {"prepare", Value(""), "a behaviour file run right after the beam to reach the starting pose "
                             "(relative to this config; empty: none)"},
      leadInSetting(),
      {"controllerGain", Value(20.0), "the joint controller's default kp, 1/s", 0, 1000},
  };
}

ExperimentProtocol ExperimentProtocol::fromSettings(const Settings& s) {
  ExperimentProtocol p;
  const Value& agent = s.at("beamAgent");
  checkOnField(agent, 3, "[x, y, heading]");
  p.agent_x_m = agent.items()[0].asFloat();
  p.agent_y_m = agent.items()[1].asFloat();
  p.agent_heading_deg = agent.items()[2].asFloat();
  const Value& ball = s.at("beamBall");
  if (!ball.items().empty()) {
    checkOnField(ball, 2, "[x, y] (or empty)");
    p.ball_m = Vec3{ball.items()[0].asFloat(), ball.items()[1].asFloat(), kBallRadius_m};
  }
  if (const Value& v = s.at("ballVelocity"); !v.items().empty()) {
    if (ball.items().empty())
      throw InputError(v.where.describe() + ": 'ballVelocity' needs 'beamBall': where the ball starts from");
    if (v.items().size() != 2)
      throw InputError(v.where.describe() + ": 'ballVelocity' must be [vx, vy] (m/s), not " +
                       std::to_string(v.items().size()) + " numbers");
    p.ball_velocity_m_s = {v.items()[0].asFloat(), v.items()[1].asFloat(), 0};
    if (std::hypot(p.ball_velocity_m_s.x, p.ball_velocity_m_s.y) > 30)
      throw InputError(v.where.describe() + ": 'ballVelocity' is faster than 30 m/s; no kick sends a ball that fast");
  }
  p.wait_before_s = s.real("waitBefore");
  p.gyro_stabilization = s.flag("useGyroStabilization");
  p.stabilization_timeout_s = s.real("stabilizationTimeout");
  p.wait_after_s = s.real("waitAfter");
  p.end_when_still = s.flag("endWhenStill");
  p.max_behaviour_s = s.real("maxBehaviourTime");
  p.repeat = static_cast<int>(s.integer("repeat"));
  p.end_on_fall = s.flag("endOnFall");
  p.controller.kp = s.real("controllerGain");
  return p;
}

ExperimentOutcome runExperiment(Simulator& simulator, Skill& behaviour, const ExperimentLeadUp& lead_up,
                                const ExperimentProtocol& protocol, std::uint64_t seed, const CycleObserver& observer) {
  ObservedSimulator sim(simulator, observer);
  ExperimentOutcome data;
  JointController controller(protocol.controller);
  const double h = sim.cycle_s();
  double start_time = 0;
  std::optional<double> behaviour_start;
  try {
    sim.reset(seed);
    // The ball first: on the server the ball rests at the centre of the field until it is
    // placed, and a robot beamed there would land with its feet in it.
    if (protocol.ball_m) sim.placeBall(*protocol.ball_m, {});
    sim.beamAgent(protocol.agent_x_m, protocol.agent_y_m, protocol.agent_heading_deg);
    start_time = sim.perception().time_s;
    controller.reset(sim.perception());

    const auto runToItsEnd = [&](Skill& skill) {
      skill.start(sim.perception());
      for (double t = 0; !skill.finished() && t < protocol.max_behaviour_s; t += h)
        sim.step(controller.command(skill.execute(sim.perception()), sim.perception(), h));
    };
    if (lead_up.prepare) runToItsEnd(*lead_up.prepare);
    if (protocol.gyro_stabilization) {
      double waited = 0;
      do {
        sim.step(controller.hold(sim.perception(), h));
        waited += h;
      } while (!gyroStill(sim.perception(), protocol.gyro_threshold_deg_s) &&
               waited < protocol.stabilization_timeout_s);
      data.stabilized = gyroStill(sim.perception(), protocol.gyro_threshold_deg_s);
    } else {
      for (double t = h / 2; t < protocol.wait_before_s; t += h) sim.step(controller.hold(sim.perception(), h));
    }
    // The ball where it belongs, at rest (or passed), whatever the settling did to it.
    if (protocol.ball_m) sim.placeBall(*protocol.ball_m, protocol.ball_velocity_m_s);
    for (Skill* lead_in : lead_up.lead_in)
      if (!data.fell) {
        runToItsEnd(*lead_in);
        data.fell = sim.groundTruth().fallen;
      }

    const GroundTruth initial = sim.groundTruth();
    data.stabilization_time_s = sim.perception().time_s - start_time;
    data.agent_initial_position_m = initial.torso_position_m;
    data.agent_initial_orientation_deg = initial.torso_heading_deg;
    data.ball_initial_position_m = initial.ball_position_m;
    data.agent_final_position_m = initial.torso_position_m;
    data.ball_final_position_m = initial.ball_position_m;
    data.agent_final_orientation_deg = initial.torso_heading_deg;

    // The fall and the heading, every cycle: a turn of more than half a circle is only seen so.
    double heading = initial.torso_heading_deg;
    const auto track = [&](const GroundTruth& now) {
      data.fell = data.fell || now.fallen;
      const double tilt = std::acos(std::clamp(now.torso_up.z, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
      if (std::isfinite(tilt)) data.max_tilt_deg = std::max(data.max_tilt_deg, tilt);
      data.agent_turn_deg += std::remainder(now.torso_heading_deg - heading, 360.0);
      heading = now.torso_heading_deg;
    };
    behaviour_start = sim.perception().time_s;
    const auto fallen_and_done = [&] { return data.fell && protocol.end_on_fall; };
    for (int run = 0; run < protocol.repeat && data.failure.empty() && !fallen_and_done(); ++run) {
      behaviour.start(sim.perception());
      while (!behaviour.finished()) {
        if (sim.perception().time_s - *behaviour_start > protocol.max_behaviour_s) {
          data.failure = "the behaviour did not finish within maxBehaviourTime = " +
                         std::to_string(protocol.max_behaviour_s) + " s";
          break;
        }
        sim.step(controller.command(behaviour.execute(sim.perception()), sim.perception(), h));
        track(sim.groundTruth());
        if (fallen_and_done()) break;
      }
    }
    data.behaviour_duration_s = sim.perception().time_s - *behaviour_start;
    behaviour_start.reset();

    for (double t = h / 2; data.failure.empty() && !fallen_and_done() && t < protocol.wait_after_s; t += h) {
      sim.step(controller.hold(sim.perception(), h));
      const GroundTruth now = sim.groundTruth();
      track(now);
      if (protocol.end_when_still && norm(now.ball_velocity_m_s) < kStillBallSpeed_m_s &&
          gyroStill(sim.perception(), protocol.gyro_threshold_deg_s))
        break;
    }
  } catch (const SimulatorRestarted&) {
    throw;  // the experiment is run again from the start (ExperimentSetup::run)
  } catch (const std::exception& e) {
    data.failure = e.what();
  }
  try {
    // The times first: a diverged simulator refuses its ground truth (the kernel's guard throws).
    data.simulation_time_s = sim.perception().time_s - start_time;
    if (behaviour_start) data.behaviour_duration_s = sim.perception().time_s - *behaviour_start;  // cut short
    const GroundTruth final_truth = sim.groundTruth();
    if (data.failure.empty() || std::isfinite(final_truth.torso_position_m.x)) {
      data.agent_final_position_m = final_truth.torso_position_m;
      data.agent_final_orientation_deg = final_truth.torso_heading_deg;
      data.ball_final_position_m = final_truth.ball_position_m;
      data.fell = data.fell || final_truth.fallen;
    }
  } catch (const std::exception& e) {
    if (data.failure.empty()) data.failure = e.what();
  }
  data.agent_displacement_m = minus(data.agent_final_position_m, data.agent_initial_position_m);
  data.ball_displacement_m = minus(data.ball_final_position_m, data.ball_initial_position_m);
  return data;
}

}  // namespace skillforge::kernel
