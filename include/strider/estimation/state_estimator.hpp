#pragma once
// The estimation stage (paper, section 4.1): attitude, support foot, COM position and velocity
// relative to the support foot, every 20 ms cycle.
//
//   EstimatorInput  = the measurements of one cycle: gyro, accelerometer, foot loads, and the
//                     forward kinematics of the measured joint angles (COM and both sole frames
//                     in the torso frame). make_estimator_input() builds it from a Perception.
//   EstimatedState  = step(input, params, workspace)   (estimated_state.hpp)
//
// Per cycle:
//  1. attitude_step (attitude_filter.hpp): world_R_torso from gyro + accelerometer.
//  2. support_step (support_detector.hpp): contacts and support foot from the foot loads.
//  3. For each foot f: f_R_torso = Rz(-heading_f) * world_R_torso, heading_f the yaw of the
//     foot's x axis in the world; f_p_com = f_R_torso * (torso_p_com - torso_p_sole_f). The
//     support foot's values are the outputs ("the support foot is considered to be in flat contact
//     with the ground, which is not always true. Therefore, the whole body orientation with respect
//     to the ground should be added", section 4.1: the IMU's tilt, not the foot's, levels the frame).
//  4. support_v_com = lag(d/dt support_p_com): the finite difference over one cycle of the COM
//     in the current support frame (both feet are tracked, so a support switch differences the new
//     support foot's own previous value), then the first-order lag of lag_filter.hpp with time
//     constant com_velocity_time_constant_s. On a switch the filter's state is turned into the
//     new frame (by the heading difference of the two feet).
// Nothing allocates (fixed-size Eigen only); the workspace holds the filters' states.

#include "strider/common/params.hpp"
#include "strider/estimation/attitude_filter.hpp"
#include "strider/estimation/estimated_state.hpp"
#include "strider/estimation/lag_filter.hpp"
#include "strider/estimation/support_detector.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/robot/kinematics.hpp"

#include <Eigen/Core>

#include <array>

namespace strider::estimation {

struct EstimatorParams {
  AttitudeFilterParams attitude;
  SupportDetectorParams support;
  double com_velocity_time_constant_s = 0.0;  // first-order lag of the COM velocity, s
};

// Block "estimator" with sub-blocks "attitude" and "support" (units, defaults, bounds, meaning).
void declare_params(params::Block& root, EstimatorParams& p);

struct EstimatorInput {
  Eigen::Vector3d torso_gyro_rad_s = Eigen::Vector3d::Zero();
  bool has_gyro = false;
  Eigen::Vector3d torso_accel_m_s2 = Eigen::Vector3d::Zero();
  bool has_accel = false;
  double left_load_n = 0.0;   // foot (+ toe) normal force, N, >= 0
  double right_load_n = 0.0;
  // Forward kinematics of the measured joint angles:
  Eigen::Vector3d torso_p_com_m = Eigen::Vector3d::Zero();
  std::array<Eigen::Matrix3d, 2> torso_R_foot{Eigen::Matrix3d::Identity(),
                                              Eigen::Matrix3d::Identity()};  // [0] left, [1] right
  std::array<Eigen::Vector3d, 2> torso_p_sole_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

struct EstimatorWorkspace {
  AttitudeFilterState attitude;
  SupportDetectorState support;
  LagFilter<3> com_velocity;
  std::array<Eigen::Vector3d, 2> previous_foot_p_com_m{Eigen::Vector3d::Zero(),
                                                       Eigen::Vector3d::Zero()};
  std::array<double, 2> previous_heading_rad{0.0, 0.0};
  bool has_previous = false;
};

EstimatedState step(const EstimatorInput& in, const EstimatorParams& params, EstimatorWorkspace& ws);

// Foot load from one FRP: its normal force (foot-frame z) while present, else 0.
double foot_load_n(const protocol::FootContact& contact);

// The estimator's input from a decoded perception: gyro, accelerometer, foot (+ toe) loads, and
// the forward kinematics of the perceived joint angles (absent joints count as 0). fk is the
// caller's preallocated FK workspace (it holds every body's pose afterwards). No allocation.
EstimatorInput make_estimator_input(const robot::KinematicModel& kinematics,
                                    const protocol::Perception& perception, robot::FkResult& fk);

}  // namespace strider::estimation
