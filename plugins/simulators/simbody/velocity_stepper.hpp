// The NAO's world advanced one 20 ms agent cycle at a time by a velocity-level time stepper on
// Simbody's public API (docs/platform.md, item 9). Two contact models:
//  - rigid (the fast mode): one step per cycle, like SimSpark's ODE, contacts as rows below;
//  - compliant (the reference): Simbody's compliant contact forces (compliant_contact.hpp)
//    in the unconstrained velocity, with small substeps and no contact rows.
// The joint motors are the same in both. Each step solves together:
//  - one row per joint motor, as ODE's hinge motor that SimSpark's effectors drive: it brings
//    the joint speed to the commanded speed (never past a joint limit), its impulse bounded by
//    h * torque limit. These rows are eliminated exactly: with the joint speeds prescribed,
//    the contacts only move the free coordinates (the torso's 6 and the ball's 6), whose mass
//    matrix block M_rr is all the solve needs (a Schur complement). A motor that would need
//    more than its limit is pinned at the limit, its joint joins the free coordinates with its
//    stops, and the rest is solved again; a pinned motor whose joint then runs past its target
//    is let go again.
//  - per contact, a normal row (impulse >= 0, a speculative gap, a small penetration
//    correction, restitution for the ball) and two friction rows (|impulse| <= mu * normal),
//    optionally softened as ODE's CFM softens them (slip, softness), by projected
//    Gauss-Seidel on the Schur complement, warm-started from the last step.
// Then u+ = u + h M^-1 (f - C) + M^-1 J^T lambda and q+ = q + h N(q) u+.
// Gauss-Seidel on all rows at once does not do: the hip links weigh 0.09 kg and make the joint
// rows so ill-conditioned that a standing robot sags and falls.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "compliant_contact.hpp"
#include "contact_detection.hpp"
#include "tree_kinematics.hpp"

namespace skillforge::simbody {

struct VelocityStepperParams {
  int iterations = 30;                // Gauss-Seidel sweeps per step
  double motor_torque_limit_Nm = kMotorTorqueLimit_Nm;
  double ground_friction = 1.0;       // robot on the floor
  double ground_softness = 0;         // robot on the floor: ODE's soft CFM, m/s per N (0: rigid)
  double ground_slip = 0;             // robot on the floor: ODE's force-dependent slip, m/s per N (0: none)
  double ball_ground_friction = 1.0;
  double ball_robot_friction = 0.5;
  double ball_restitution = 0.8;      // SimSpark's ball: bounce 0.8 above 0.8 m/s
  double restitution_min_speed_m_s = 0.8;
  double ball_linear_drag = 0.01;     // SimSpark's DragController, N per m/s
  double ball_angular_drag = 0.00005; // N m per rad/s
  double penetration_slop_m = 0.0005;
  double penetration_recovery = 0.2;  // fraction of a penetration undone per step (ODE's ERP)
  double regularization = 1e-6;       // added to each row's effective inverse mass
  ContactMargins margins;
  bool compliant_contact = false;     // the reference mode
  double compliant_step_s = 0.0005;   // its substep
};

struct CycleReadings {
  FootPressure left_foot, right_foot;   // in each foot's frame (x forward, y left, z up)
  SimTK::Vec3 torso_acceleration_m_s2;  // world frame, over the last cycle
};

class VelocityStepper {
 public:
  explicit VelocityStepper(const VelocityStepperParams& params);
  VelocityStepper(const VelocityStepper&) = delete;
  VelocityStepper& operator=(const VelocityStepper&) = delete;

  const NaoSystem& nao() const { return nao_; }
  // The current state; it may be changed between cycles (beam, ball), then call changed().
  SimTK::State& state() { return state_; }
  // After a reset or a beam nothing of the last step carries over: an experiment's result must
  // not depend on what the instance ran before.
  void changed();
  // One agent cycle: joint speed targets (rad/s), already clamped to the joint speed limit.
  void cycle(const JointVelocities& command, double cycle_s);
  const CycleReadings& readings() const { return readings_; }

 private:
  struct Row {              // a contact row, or a joint stop
    double target;          // J v+ >= target (normal), = 0 within the friction cone (friction)
    int normal_row = -1;    // friction rows: their normal row; -1 for a normal row
    double friction = 0;
    double compliance = 0;  // ODE's CFM, J v+ = target - compliance * impulse: slip, softness
    int cache = -1;         // warm-start slot
  };
  void step(const JointVelocities& command, double h);
  void addContactRows(const Contact& contact, double h);
  double bounceTarget(const Contact& contact, int normal_row, double h) const;
  void contactRows(const Contact& contact, const SimTK::Vec3 (&directions)[3], int first_row);
  void solve(const JointVelocities& motor_target, double motor_impulse, double h);
  int addStopRows(std::size_t joint, int m, double h);
  void gaussSeidel(int m);
  Eigen::VectorXd M_EE(const Eigen::VectorXd& x) const;
  void measureFeet(double h);

  VelocityStepperParams params_;
  NaoSystem nao_;
  std::unique_ptr<CompliantContact> compliant_;  // the reference mode only
  std::unique_ptr<TreeKinematics> tree_;
  SimTK::State state_;
  int n_ = 0;  // mobilities
  CycleReadings readings_;

  std::vector<Contact> contacts_;
  std::vector<Row> rows_;
  std::vector<int> contact_first_row_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_;  // rows x n, first rows_.size() used
  Eigen::MatrixXd M_;        // n x n mass matrix
  Eigen::MatrixXd M_rr_, M_rE_, J_r_, J_E_, Y_, schur_;  // the blocks of one solve
  Eigen::LLT<Eigen::MatrixXd> M_rr_factor_;
  Eigen::VectorXd v_, lambda_, offset_, w_;
  std::vector<int> free_, prescribed_;    // coordinates: free (r) and prescribed joint speeds (E)
  std::vector<int> joint_of_coordinate_;  // by mobility: its joint, or -1 (torso, ball)
  std::vector<double> warm_;  // last step's contact impulses by slot
  SimTK::Vector u_, qdot_;
};

}  // namespace skillforge::simbody
