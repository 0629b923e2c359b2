#include "rig/trial/timeline.hpp"

#include <cstdio>

namespace rig::trial {

TimelineWriter::TimelineWriter(std::ostream& out) : out_(out) {
  out_ << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_deg,pitch_deg,yaw_deg,"
          "est_x_m,est_y_m,est_z_m,est_vx_mps,est_vy_mps,est_vz_mps,"
          "est_roll_deg,est_pitch_deg,est_yaw_deg,m1_us,m2_us,m3_us,m4_us,"
          "U,D,L,R,kappa,spike,collision,command,fc_mode,clearance_m\n";
}

void TimelineWriter::write(const TimelineRow& r) {
  char buf[640];
  const int n = std::snprintf(
      buf, sizeof buf,
      "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"
      "%.2f,%.2f,%.2f,%u,%u,%u,%u,%.3f,%.3f,%.3f,%.3f,%.3f,%d,%d,%s,%s,%.4f\n",
      r.t_s, r.pos_m[0], r.pos_m[1], r.pos_m[2], r.vel_mps[0], r.vel_mps[1], r.vel_mps[2],
      r.rpy_deg[0], r.rpy_deg[1], r.rpy_deg[2], r.est_pos_m[0], r.est_pos_m[1], r.est_pos_m[2],
      r.est_vel_mps[0], r.est_vel_mps[1], r.est_vel_mps[2], r.est_rpy_deg[0], r.est_rpy_deg[1],
      r.est_rpy_deg[2], r.motor_us[0], r.motor_us[1], r.motor_us[2], r.motor_us[3],
      static_cast<double>(r.u), static_cast<double>(r.d), static_cast<double>(r.l),
      static_cast<double>(r.r), static_cast<double>(r.kappa), r.spike ? 1 : 0,
      r.collision ? 1 : 0, r.command.c_str(), r.fc_mode.empty() ? "-" : r.fc_mode.c_str(),
      r.clearance_m);
  if (n > 0) out_.write(buf, n < static_cast<int>(sizeof buf) ? n : static_cast<int>(sizeof buf) - 1);
}

}  // namespace rig::trial
