#pragma once
// The per-cycle log of a scenario run: one fixed-size row a cycle, in a buffer reserved up
// front (RunLog::reserve), so the stepping loop allocates nothing while the reservation lasts.
// Written as CSV after the run (write_csv); the column names are csv_header().

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "strider/common/joints.hpp"

namespace strider::scenario {

struct CycleRow {
  double time_s = 0.0;
  int episode = 0;
  // The command given to the walk (after the scenario, before the walk's lag filter).
  double cmd_x_m = 0.0, cmd_y_m = 0.0, cmd_alpha_rad = 0.0;
  bool walk = false;
  int walk_state = 0;    // walk::WalkState as its underlying value (the CSV names it)
  int support_left = 1;  // 1: the support foot is the left one
  int emergency_cause = 0;  // walk::EmergencyCause of the current or last Emergency (named in the CSV)
  // The walk's plan frame (support sole): reference and estimated (measured) COM, ZMP.
  double com_ref_x_m = 0.0, com_ref_y_m = 0.0, com_ref_z_m = 0.0;
  double com_est_x_m = 0.0, com_est_y_m = 0.0, com_est_z_m = 0.0;
  double zmp_ref_x_m = 0.0, zmp_ref_y_m = 0.0;
  double zmp_cmd_x_m = 0.0, zmp_cmd_y_m = 0.0;
  // Footsteps: both feet in the footstep planner's odometry frame.
  double left_x_m = 0.0, left_y_m = 0.0, left_yaw_rad = 0.0;
  double right_x_m = 0.0, right_y_m = 0.0, right_yaw_rad = 0.0;
  JointArray<double> joint_target_rad{};
  JointArray<double> joint_angle_rad{};
  // Ground truth (field frame).
  double torso_x_m = 0.0, torso_y_m = 0.0, torso_z_m = 0.0;
  double torso_yaw_rad = 0.0, torso_tilt_rad = 0.0;
  double com_x_m = 0.0, com_y_m = 0.0, com_z_m = 0.0;
  bool fallen = false;
  std::size_t frozen_joints = 0;  // GroundTruth::frozen_joints (the self-collision freeze)
  // The attitude estimate's error, torso frame: the rotation vector (small angle, about x then
  // y) that turns the estimated up onto the true one at the time of the perception the estimate
  // came from (the row's other truths are a cycle later, after the step). +x: the torso leans
  // further left than estimated; +y: further forward.
  double tilt_error_x_rad = 0.0, tilt_error_y_rad = 0.0;
  bool attitude_corrected = false;  // EstimatedState::attitude_corrected
  // Ground truth of the feet bodies' centres (field frame); NaN where the world knows only the
  // torso (GroundTruth::body_count 0).
  double left_foot_x_m = 0.0, left_foot_y_m = 0.0, right_foot_x_m = 0.0, right_foot_y_m = 0.0;
};

class RunLog {
 public:
  void reserve(std::size_t rows) { rows_.reserve(rows); }
  // Appends a row; allocates only if the reservation is exhausted.
  void push(const CycleRow& row) { rows_.push_back(row); }
  const std::vector<CycleRow>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }
  bool empty() const { return rows_.empty(); }
  void clear() { rows_.clear(); }
  std::size_t capacity() const { return rows_.capacity(); }

 private:
  std::vector<CycleRow> rows_;
};

std::string csv_header();
// Throws std::runtime_error if the file cannot be written.
void write_csv(const RunLog& log, const std::filesystem::path& file);

}  // namespace strider::scenario
