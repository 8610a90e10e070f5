#include "strider/scenario/run_log.hpp"

// write_csv is in report.cpp, with the scenarios' other files.

namespace strider::scenario {

std::string csv_header() {
  std::string h =
      "time_s,episode,cmd_x_m,cmd_y_m,cmd_alpha_rad,walk,walk_state,support_left,emergency_cause,"
      "com_ref_x_m,com_ref_y_m,com_ref_z_m,com_est_x_m,com_est_y_m,com_est_z_m,"
      "zmp_ref_x_m,zmp_ref_y_m,zmp_cmd_x_m,zmp_cmd_y_m,"
      "left_x_m,left_y_m,left_yaw_rad,right_x_m,right_y_m,right_yaw_rad";
  for (const auto& n : kJointNames) h += ",target_" + std::string(n.label) + "_rad";
  for (const auto& n : kJointNames) h += ",angle_" + std::string(n.label) + "_rad";
  h += ",torso_x_m,torso_y_m,torso_z_m,torso_yaw_rad,torso_tilt_rad,com_x_m,com_y_m,com_z_m,fallen,frozen_joints";
  h += ",tilt_error_x_rad,tilt_error_y_rad,attitude_corrected";
  h += ",left_foot_x_m,left_foot_y_m,right_foot_x_m,right_foot_y_m";
  return h;
}

}  // namespace strider::scenario
