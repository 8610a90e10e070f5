#include "strider/scenario/run_log.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "strider/walk/state_machine.hpp"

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
  return h;
}

void write_csv(const RunLog& log, const std::filesystem::path& file) {
  const auto closer = [](std::FILE* f) { std::fclose(f); };
  std::unique_ptr<std::FILE, decltype(closer)> f(std::fopen(file.c_str(), "w"), closer);
  if (!f) throw std::runtime_error("cannot write " + file.string());
  std::FILE* out = f.get();
  std::fprintf(out, "%s\n", csv_header().c_str());
  for (const CycleRow& r : log.rows()) {
    const std::string_view state = walk::state_name(static_cast<walk::WalkState>(r.walk_state));
    const std::string_view cause = walk::cause_name(static_cast<walk::EmergencyCause>(r.emergency_cause));
    std::fprintf(out, "%.2f,%d,%.5f,%.5f,%.5f,%d,%.*s,%d,%.*s", r.time_s, r.episode, r.cmd_x_m, r.cmd_y_m,
                 r.cmd_alpha_rad, r.walk ? 1 : 0, static_cast<int>(state.size()), state.data(),
                 r.support_left, static_cast<int>(cause.size()), cause.data());
    for (double v : {r.com_ref_x_m, r.com_ref_y_m, r.com_ref_z_m, r.com_est_x_m, r.com_est_y_m,
                     r.com_est_z_m, r.zmp_ref_x_m, r.zmp_ref_y_m, r.zmp_cmd_x_m, r.zmp_cmd_y_m,
                     r.left_x_m, r.left_y_m, r.left_yaw_rad, r.right_x_m, r.right_y_m, r.right_yaw_rad})
      std::fprintf(out, ",%.5f", v);
    for (double v : r.joint_target_rad) std::fprintf(out, ",%.5f", v);
    for (double v : r.joint_angle_rad) std::fprintf(out, ",%.5f", v);
    for (double v : {r.torso_x_m, r.torso_y_m, r.torso_z_m, r.torso_yaw_rad, r.torso_tilt_rad,
                     r.com_x_m, r.com_y_m, r.com_z_m})
      std::fprintf(out, ",%.5f", v);
    std::fprintf(out, ",%d,%zu,%.5f,%.5f,%d\n", r.fallen ? 1 : 0, r.frozen_joints, r.tilt_error_x_rad,
                 r.tilt_error_y_rad, r.attitude_corrected ? 1 : 0);
  }
  if (std::ferror(out)) throw std::runtime_error("error writing " + file.string());
}

}  // namespace strider::scenario
