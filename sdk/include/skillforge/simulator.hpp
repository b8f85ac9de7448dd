// A physics world with one NAO and a ball, stepped one 20 ms agent cycle at a time.
// Each worker owns its own instance; instances share nothing.
#pragma once

#include <cstdint>
#include <string>

#include "skillforge/settings.hpp"
#include "skillforge/version.hpp"
#include "skillforge/world.hpp"

namespace skillforge {

struct SimulatorContext {
  const Settings& settings;
  std::uint64_t seed;  // the first experiment's noise seed (reset() gives each its own)
  // A folder where the simulator may leave what a user needs to debug a failure (a crashed
  // server's log), e.g. the run directory; empty: the working directory. Say where in the error.
  std::string diagnostics_dir;
};

// A simulator plugin may also declare
//   static void checkSettings(const Settings& settings);
// which throws InputError for settings it cannot run with, without building a world (nor
// starting a server). `skillforge check` and a job's start call it; a plugin without one is
// checked by building an instance and dropping it.
class SKILLFORGE_EXPORT Simulator {
 public:
  virtual ~Simulator() = default;

  // Back to the initial state: the NAO standing with all joints at 0, the ball at rest. Noise
  // (when enabled) is drawn from experiment_seed from here on, so an experiment's result does
  // not depend on which instance ran it or what ran before.
  virtual void reset(std::uint64_t experiment_seed) = 0;
  // Move the agent to (x, y) facing heading_deg, at any time (no play-mode restriction).
  virtual void beamAgent(double x_m, double y_m, double heading_deg) = 0;
  // Put the ball anywhere, with a velocity.
  virtual void placeBall(const Vec3& position_m, const Vec3& velocity_m_s) = 0;
  // Advance one agent cycle with these joint speed commands (rad/s, clamped by the simulator).
  // Throws RuntimeError when the simulation diverges.
  virtual const Perception& step(const JointVelocities& command) = 0;
  virtual const Perception& perception() const = 0;
  virtual GroundTruth groundTruth() const = 0;
  // Seconds per step() (SimSpark: 0.02).
  virtual double cycle_s() const { return 0.02; }

  // For replays (skillforge run --record): the bodies to draw, once, and each one's pose now,
  // in the same order. A simulator that cannot tell gives none and replays show only the ball.
  virtual std::vector<BodyModel> bodyModels() const { return {}; }
  virtual std::vector<Pose> bodyPoses() const { return {}; }
};

}  // namespace skillforge
