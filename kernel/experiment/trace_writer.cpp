#include "experiment/trace_writer.hpp"

#include "skillforge/error.hpp"

namespace skillforge::kernel {

TraceWriter::TraceWriter(const std::filesystem::path& file) : file_(file), out_(file) {
  if (!out_) throw InputError(file.string() + ": cannot write the trace file");
  out_ << "time_s,torso_x_m,torso_y_m,torso_z_m,torso_heading_deg,torso_up_z,fallen,ball_x_m,ball_y_m,ball_z_m,"
          "ball_vx_m_s,ball_vy_m_s,ball_vz_m_s,left_foot_x_m,left_foot_y_m,left_foot_z_m,right_foot_x_m,right_foot_y_m,"
          "right_foot_z_m,gyro_x_deg_s,gyro_y_deg_s,gyro_z_deg_s,acc_x_m_s2,acc_y_m_s2,acc_z_m_s2,left_foot_force_n,right_foot_force_n";
  for (const auto& joint : kJoints) out_ << ',' << joint.name << "_deg";
  for (const auto& joint : kJoints) out_ << ',' << joint.effector << "_rad_s";
  out_ << '\n';
}

CycleObserver TraceWriter::observer() {
  return [this](const Simulator&, const Perception& p, const GroundTruth& g, const JointVelocities& c) {
    write(p, g, c);
  };
}

void TraceWriter::write(const Perception& p, const GroundTruth& g, const JointVelocities& command) {
  out_ << p.time_s << ',' << g.torso_position_m.x << ',' << g.torso_position_m.y << ',' << g.torso_position_m.z << ','
       << g.torso_heading_deg << ',' << g.torso_up.z << ',' << (g.fallen ? 1 : 0) << ',' << g.ball_position_m.x << ','
       << g.ball_position_m.y << ',' << g.ball_position_m.z;
  for (const Vec3* v : {&g.ball_velocity_m_s, &g.left_foot_m, &g.right_foot_m}) out_ << ',' << v->x << ',' << v->y << ',' << v->z;
  out_ << ',' << p.gyro_deg_s.x << ',' << p.gyro_deg_s.y << ','
       << p.gyro_deg_s.z << ',' << p.accel_m_s2.x << ',' << p.accel_m_s2.y << ',' << p.accel_m_s2.z << ','
       << p.left_foot.force_n.z << ',' << p.right_foot.force_n.z;
  for (double angle : p.joint_angle_deg) out_ << ',' << angle;
  for (double speed : command) out_ << ',' << speed;
  out_ << '\n';
}

}  // namespace skillforge::kernel
