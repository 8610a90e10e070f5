#pragma once
// The world model: where the robot is on the field, where the ball and the other players are,
// from the restricted
// vision perceptor (a See every third cycle), the walk's odometry and the gyro
// (DESIGN.md, "The player around the walk": WorldModel -> WorldState).
//
// Frames. The field frame is the server's (world/field.hpp): the robot's pose is (x, y, theta),
// theta the heading of the torso's x axis on the ground. Vision is read in the LEVELLED torso
// frame: the torso frame turned by the estimator's tilt (roll, pitch), so that its x-y plane is
// the ground's; a seen object's polar coordinates (camera at the head centre, head pose by forward
// kinematics of the measured neck joints) become a vector in that frame, whose horizontal part is
// what the filters use.
//
// Self-localisation: an extended Kalman filter over (x, y, theta).
//   predict  each cycle: the walk's odometry (the torso's planned displacement, in the robot's
//            frame) and the gyro's yaw rate (vertical component in the levelled frame); process
//            noise grows with the motion, and sharply while the robot is down (falls and get-ups
//            turn it in ways neither measures);
//   update   each seen landmark (corner flags, goal posts) as range and bearing on the ground,
//            with a gate on the innovation's Mahalanobis distance; vision is skipped while the
//            torso tilts more than max_tilt_rad (the tilt estimate is poor then);
//   lines    while the pose is sure (SDs below line_max_sd_m, line_max_heading_sd_rad), each
//            seen field line is put on the field with the estimate and matched to the known line
//            nearest it that runs the same way (within line_max_angle_rad) and overlaps it; each of
//            its two end points then gives one measurement, its distance across that line (zero),
//            gated at 99 %. End points clipped by the view still lie on the line, so a partial
//            sighting counts too.
//   re-fix   with two or more landmarks seen in one See the pose has a closed-form solution (a
//            least-squares fit of the seen vectors to the landmarks' positions); it replaces the
//            filter's estimate when the filter has no estimate yet, or when the gate has refused
//            the landmarks of refix_after_rejects Sees in a row (a beam the agent did not note, a
//            fall that turned it): the filter never stays lost while it sees the field.
// Ball: a constant-velocity Kalman filter on the ground (moving_point.hpp) with the velocity
// decaying as the server's rolling ball does; measured from each See that has it, its noise
// growing with the distance and with the pose's uncertainty.
// Players: the same filter for each other player the server names (team, id 1-11): teammates
// (set_team's name) and opponents apart. A player's point is the middle of its seen feet, or its
// head's ground point when no foot is seen.
//
// Everything is fixed-size; update() allocates nothing.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "strider/protocol/perception.hpp"
#include "strider/world/moving_point.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/robot_model.hpp"

namespace strider::world {

struct WorldModelParams {
  double odometry_scale = 0.8;            // the part of the planned displacement the walk realises (measured)
  double odometry_noise_fraction = 0.3;   // translation noise per metre moved (the walk realises ~0.8 of its plan)
  double odometry_noise_m = 0.002;        // ... and per cycle
  double yaw_noise_fraction = 0.1;        // heading noise per radian turned
  double yaw_noise_rad = 0.002;           // ... and per cycle
  double down_noise_m = 0.02;             // per cycle while the robot is down
  double down_noise_rad = 0.05;
  double range_noise_fraction = 0.02;     // landmark range: this fraction of the range ...
  double range_noise_m = 0.05;            // ... plus this
  double bearing_noise_rad = 0.01;
  double gate_chi2 = 13.8;                // 2 degrees of freedom, 99.9 %
  int refix_after_rejects = 6;            // Sees with all landmarks refused before a re-fix
  double max_tilt_rad = 0.35;             // no vision above this torso tilt
  bool use_lines = true;                  // field lines update the pose (once it is sure enough)
  double line_noise_fraction = 0.03;      // a seen line point's noise across the line, per metre of distance
  double line_noise_m = 0.05;             // ... plus this
  double line_gate_chi2 = 6.63;           // 1 degree of freedom, 99 %
  double line_max_sd_m = 0.5;             // lines only while the position SD is below this (they repeat) ...
  double line_max_heading_sd_rad = 0.1;   // ... and the heading SD below this (a turned estimate matches wrong lines)
  double line_min_length_m = 0.3;         // a shorter seen piece gives no direction to match
  double line_max_angle_rad = 0.3;        // it matches a field line within this angle
  double ball_friction_per_s = 1.6;       // the ball's velocity decays by exp(-this t) (measured in the simulator: 1.5-1.7 /s)
  double ball_accel_noise_m_s2 = 6.0;     // the ball filter's process noise
  double ball_noise_fraction = 0.02;      // ball position noise per metre of distance
  double ball_noise_m = 0.03;
  double ball_forget_s = 3.0;             // unseen this long: no ball estimate
  double player_friction_per_s = 1.0;     // an unseen player's velocity dies out over ~1 s
  double player_accel_noise_m_s2 = 2.0;   // walking, stopping, falling
  double player_noise_fraction = 0.03;    // player position noise per metre of distance
  double player_noise_m = 0.08;           // ... plus this (a body, not a point)
  double player_forget_s = 4.0;           // unseen this long: no estimate
};

struct Pose2 {
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
};

// Another player, as tracked.
struct TrackedPlayer {
  bool known = false;                   // seen within player_forget_s
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();    // field frame, on the ground
  Eigen::Vector2d v_m_s = Eigen::Vector2d::Zero();
  double age_s = 0.0;                   // since it was last seen
};
inline constexpr std::size_t kTrackedPlayers = 22;
constexpr std::size_t player_slot(bool teammate, int unum) {
  return (teammate ? 0u : 11u) + static_cast<std::size_t>(unum - 1);
}

struct WorldState {
  bool localised = false;               // the filter has an estimate
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of (x, y, theta)
  int landmarks_seen = 0;               // in the last See
  int landmarks_used = 0;               // ... that passed the gate
  int lines_seen = 0;                   // field lines in the last See
  int lines_used = 0;                   // ... matched to a field line and used
  std::uint64_t refixes = 0;            // closed-form fixes taken over the filter
  std::uint64_t rejected = 0;           // landmark readings the gate refused
  bool ball_known = false;              // a ball estimate (seen within ball_forget_s)
  Eigen::Vector2d ball_p_m = Eigen::Vector2d::Zero();    // field frame, on the ground
  Eigen::Vector2d ball_v_m_s = Eigen::Vector2d::Zero();
  double ball_age_s = 0.0;              // since it was last seen
  // Teammates 1-11 at [0, 11), opponents 1-11 at [11, 22): index player_slot(teammate, unum).
  std::array<TrackedPlayer, kTrackedPlayers> players{};
  int players_known = 0;
  double position_sd_m() const;         // sqrt of the larger eigenvalue of the (x, y) block
  double heading_sd_rad() const;
};

// The closed-form pose from landmarks seen at once: `seen` vectors (ground plane, robot frame) to
// the landmarks at `field` (field frame); n >= 2. The least-squares rotation and translation.
Pose2 fit_pose(const Eigen::Vector2d* seen, const Eigen::Vector2d* field, int n);

class WorldModel {
 public:
  WorldModel(const robot::RobotModel& model, const WorldModelParams& params = {});

  // Sets the pose (a beam, a known start) with the given uncertainty.
  void reset(const Pose2& pose, double sd_m, double sd_rad);
  // Forgets the pose (the next re-fix sets it).
  void forget();
  // The own team's name and number: seen players of that team are teammates, except the one with
  // the own number (the camera sees the robot's own feet and arms). A name longer than a team
  // name can be: nobody is a teammate.
  void set_team(std::string_view name, int unum);

  struct Input {
    const protocol::Perception* perception = nullptr;
    Eigen::Matrix3d world_R_torso = Eigen::Matrix3d::Identity();  // the estimator's attitude (its tilt is used)
    Eigen::Vector3d odometry_m = Eigen::Vector3d::Zero();  // (dx, dy, dyaw) this cycle, robot frame (dyaw unused)
    bool down = false;                  // the motion stage has the robot down or getting up
    double dt_s = 0.02;
  };
  const WorldState& update(const Input& in);
  const WorldState& state() const { return state_; }

 private:
  void predict(const Input& in);
  void observe(const Input& in);
  // A seen point's field position and its covariance (its distance, the pose's uncertainty).
  void seen_point(const Eigen::Vector2d& robot_v_m, double noise_fraction, double noise_m, Eigen::Vector2d& z,
                  Eigen::Matrix2d& R) const;
  // One EKF correction of the pose with an M-dimensional measurement (innovation nu, Jacobian H,
  // noise R), refused when nu's squared Mahalanobis distance exceeds gate_chi2.
  template <int M>
  bool correct(const Eigen::Matrix<double, M, 3>& H, const Eigen::Matrix<double, M, 1>& nu,
               const Eigen::Matrix<double, M, M>& R, double gate_chi2);
  void observe_lines(const protocol::Vision& v, const Eigen::Matrix3d& level, const robot::BodyPose& head);
  void observe_players(const protocol::Vision& v, const Eigen::Matrix3d& level, const robot::BodyPose& head);

  WorldModelParams p_;
  robot::KinematicModel kinematics_;
  robot::FkResult fk_;
  Eigen::Vector3d mu_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sigma_ = Eigen::Matrix3d::Identity();
  bool has_pose_ = false;
  int rejected_sees_ = 0;
  MovingPoint ball_;
  std::array<MovingPoint, kTrackedPlayers> players_;
  protocol::TeamName team_;
  bool team_valid_ = false;
  int unum_ = 0;
  WorldState state_;
};

}  // namespace strider::world
