// The fast mode: a velocity-level time stepper on Simbody's public API (PLATFORM-NOTES item 9).
// Each step solves together:
//  - one row per joint motor, as ODE's hinge motor that SimSpark's effectors drive: it brings
//    the joint speed to the commanded speed (never past a joint limit), its impulse bounded by
//    h * torque limit. These rows are eliminated exactly (a Schur complement); a motor that
//    would need more than its limit is pinned at the limit and the rest solved again.
//  - per contact, a normal row (impulse >= 0, a speculative gap, a small penetration
//    correction, restitution for the ball) and two friction rows (|impulse| <= mu * normal),
//    by projected Gauss-Seidel on the Schur complement, warm-started from the last step.
// Then u+ = u + h M^-1 (f - C) + M^-1 J^T lambda and q+ = q + h N(q) u+.
// Gauss-Seidel on all rows at once does not do: the hip links weigh 0.09 kg and make the joint
// rows so ill-conditioned that a standing robot sags and falls.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "contact_detection.hpp"
#include "stepper.hpp"

namespace skillforge::simbody {

struct VelocityStepperParams {
  int iterations = 30;                // Gauss-Seidel sweeps per step
  double motor_torque_limit_Nm = kMotorTorqueLimit_Nm;
  double ground_friction = 1.0;       // robot on the floor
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
};

class VelocityStepper final : public Stepper {
 public:
  explicit VelocityStepper(const VelocityStepperParams& params);
  const NaoSystem& nao() const override { return nao_; }
  SimTK::State& state() override { return state_; }
  void changed() override;
  void cycle(const JointVelocities& command, double cycle_s) override;
  const CycleReadings& readings() const override { return readings_; }

 private:
  struct Row {              // a contact row, or a joint stop
    double target;          // J v+ >= target (normal), = 0 within the friction cone (friction)
    int normal_row = -1;    // friction rows: their normal row; -1 for a normal row
    double friction = 0;
    int cache = -1;         // warm-start slot
  };
  void addContactRows(const Contact& contact, double h);
  void contactRows(const Contact& contact, const SimTK::Vec3 (&directions)[3], int first_row);
  void solve(const JointVelocities& motor_target, double motor_impulse, double h);
  int addStopRows(std::size_t joint, int m, double h);
  void gaussSeidel(int m);
  void measureFeet(double h);

  VelocityStepperParams params_;
  NaoSystem nao_;
  SimTK::State state_;
  int n_ = 0;  // mobilities
  CycleReadings readings_;

  std::vector<Contact> contacts_;
  std::vector<Row> rows_;
  std::vector<int> contact_first_row_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_;  // rows x n, first rows_.size() used
  Eigen::MatrixXd W_;        // n x rows: M^-1 J^T
  Eigen::MatrixXd m_inverse_;
  Eigen::MatrixXd schur_, joint_coupling_, joint_inverse_mass_;  // S, A_EC, A_EE
  Eigen::VectorXd v_, lambda_, offset_, w_, joint_impulse_;
  std::vector<double> warm_;  // last step's contact impulses by slot
  SimTK::Matrix simtk_m_inverse_;
  SimTK::RowVector_<SimTK::Vec3> station_jacobian_;
  SimTK::Vector u_, qdot_;
};

}  // namespace skillforge::simbody
