// rcssserver3d's soccer world, without the server: the field, the goals and walls, the ball and
// one NAO built as the server builds them (server_nao.hpp), on the server's engine (ODE 0.16 in
// double precision, its dWorldStep), with the server's parameters and the server's order of
// work in a cycle:
//   the agent's hinge commands (as the hinge effector applies them), the trainer's commands,
//   drag on every body, the accelerometer's sample, collision (the contact handlers' surface
//   mixing), one dWorldStep of 0.02 s, the foot force perceptors, and the percept,
// which the agent receives one cycle later. Facts: docs/twin.md (and the server's source, read
// for facts: rcssserver3d 0.7.3 on spark 0.3.2).
#pragma once

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <ode/ode.h>
#include <skillforge/world.hpp>

#include "salt_float.hpp"
#include "server_nao.hpp"

namespace skillforge::ode_twin {

class ServerWorld {
 public:
  // A fresh server with our agent connected, as the simspark plugin leaves it: the robot spawned,
  // moved to the left team's init position, four cycles, PlayOn.
  ServerWorld();
  ~ServerWorld();
  ServerWorld(const ServerWorld&) = delete;
  ServerWorld& operator=(const ServerWorld&) = delete;

  // One server cycle with these hinge speed commands (rad/s, as the agent sent them).
  void cycle(const JointVelocities& command);
  // The trainer's (agent ... (move x y z rot)) and (ball (pos ...) (vel ...)): they act in the
  // next cycle, after its hinge commands, as a monitor's command does.
  void moveAgent(double x_m, double y_m, double z_m, double rot_deg);
  void moveBall(const Vec3& position_m, const Vec3& velocity_m_s);

  // What the agent received in the last cycle: the percept built at the end of the cycle before.
  const Perception& percept() const { return sent_; }
  // The world after the last cycle, as the monitor reports it: transforms with 6 significant digits.
  GroundTruth groundTruth() const;
  // Every body's pose in the monitor's order (kNaoBodyOrder there), in SkillForge's body frame.
  std::vector<Pose> bodyPoses() const;
  // False once a body's position or velocity is not finite, or it flies off.
  bool finite() const;

 private:
  struct Geom;
  static void nearCallback(void* data, dGeomID o1, dGeomID o2);
  void collide(dGeomID o1, dGeomID o2);
  void makeField();
  void makeRobot();
  void applyHingeCommands(const JointVelocities& command);
  void applyTrainerCommands();
  void prePhysics();
  Perception buildPercept();
  void moveAndRotateAgent(const Vec3f& pos, float angle_deg);
  void analyseSelfCollisions();
  void updateSelfCollisions();

  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID root_ = nullptr, robot_space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::vector<Geom*> geoms_;  // the user data of every geom
  dBodyID ball_ = nullptr;
  std::vector<dBodyID> bodies_;   // parallel to serverBodies()
  std::vector<dJointID> hinges_;  // parallel to serverHinges()
  std::array<std::size_t, kJointCount> hinge_of_joint_{};  // kJoints index -> serverHinges() index
  bool play_on_ = false;
  float game_time_s_ = 0;  // in PlayOn, as the server counts it (float)

  // The soccer rule on self-collisions (SoccerRuleAspect): two of the robot's boxes that overlap
  // by more than 4 cm freeze both parts' joints for 1 s, and those joints cannot freeze again for
  // 2 s more. The robot's parts do not collide physically: this rule is all the server has.
  struct RuleBox {
    std::size_t body;
    Vec3f half_extents;
    std::vector<std::size_t> freezes;   // kJoints indices of the joints it freezes
    int spared_by_next = -1;            // the box before it in the list that it does not check
  };
  std::vector<RuleBox> rule_boxes_;    // in the scene graph's order
  std::array<float, kJointCount> frozen_at_s_{};  // when each joint was frozen (-1000: not)
  std::array<bool, kJointCount> frozen_{};

  struct FootContact {
    dContactGeom where;
    dJointFeedback feedback;
  };
  struct Foot {
    std::size_t body = 0;
    std::deque<FootContact> contacts;  // newest first, as the server's list is; stays where it is
    Vec3f last_center, last_force;
  };
  std::array<Foot, 2> feet_;  // left, right (Perception's order)
  Vec3f last_torso_velocity_, acceleration_;

  struct AgentMove {
    Vec3f pos;
    float rot_deg;
  };
  std::optional<AgentMove> agent_move_;  // the trainer's, at the cycle's start
  std::optional<AgentMove> init_move_;   // the init effector's, in the cycle's PrePhysicsUpdate
  std::optional<std::pair<Vec3f, Vec3f>> ball_move_;

  Perception built_, sent_;
};

}  // namespace skillforge::ode_twin
