#pragma once
// The monitor protocol of rcssserver3d's monitor/trainer port (3200), as its SparkMonitor writes
// it (see ../shared/simspark/FACTS.md, "Monitor / trainer port 3200", and the captures
// monitor_*.txt):
//
//   full state: ((FieldLength 30)...(play_mode N))(RSG 0 1)((nd TRF (SLT m0..m15) ...) ...)
//   update:     ((time T)[changed game state])(RDS 0 1)((nd (SLT ...) ...) (nd) ...)
//
// The scene graph is the server's: two lights, the field and sky meshes, both goals, four
// border boxes, four flags, 21 field-line transforms, the ball, then one subtree per robot
// (its Space, then one transform per body in the model's order, each with its visual). Every
// transform node carries its local matrix (SLT, column-major, single precision, printed like
// the server with six significant digits); a robot's body transforms sit directly under the
// robot's identity Space, so their SLT is the body's world pose. An update writes a matrix only
// if one of its elements changed by more than 0.005 since the value last written to that
// client, as the server does; a full state writes every matrix exactly.
//
// Pure: the writer only formats a MonitorSnapshot; the server fills the snapshot from the World.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "strider/protocol/perception.hpp"
#include "strider/robot/robot_model.hpp"

namespace strider::sim {

inline constexpr int kRobotTypeCount = 5;

// A robot's bodies in the order of the server's scene graph (each a transform node under the
// robot's Space): torso, neck, head, right arm, left arm, right leg, left leg, the toe after
// each foot on type 4.
std::span<const robot::BodyId> monitor_body_order(int robot_type);

// One robot as the monitor shows it.
struct MonitorRobot {
  int robot_type = 0;                       // 0..4
  int unum = 0;                             // 0 until init
  std::optional<protocol::TeamSide> side;   // none until init
  // World pose of each body centre in SimSpark's body axes (x right, y forward, z up at the zero
  // pose), indexed by robot::BodyId; the toes are ignored unless robot_type is 4.
  std::array<Eigen::Isometry3d, robot::kBodyCount> world_T_body;

  MonitorRobot() { world_T_body.fill(Eigen::Isometry3d::Identity()); }
};

// The game state the monitor header carries.
struct MonitorGame {
  double game_time_s = 0.0;
  int half = 1;  // 1 first half, 2 second half
  int score_left = 0;
  int score_right = 0;
  protocol::PlayMode play_mode = protocol::PlayMode::BeforeKickOff;
  protocol::TeamName team_left;   // empty until a team has connected
  protocol::TeamName team_right;
};

struct MonitorSnapshot {
  MonitorGame game;
  Eigen::Isometry3d world_T_ball = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.042));
  std::vector<MonitorRobot> robots;  // in the order they were created
};

// The number the monitor header uses for a play mode: its index in the server's play_modes list
// (BeforeKickOff 0 ... pass_right 20). Unknown has none.
std::optional<int> monitor_play_mode_number(protocol::PlayMode mode);

// Single-precision column-major matrix as SimSpark keeps it; data()[i] is SLT's m_i.
using SltMatrix = Eigen::Matrix4f;
SltMatrix slt_from_pose(const Eigen::Isometry3d& world_T_node);

// SimSpark's Transform::SetLocalRotation(x, y, z): Rx * Ry * Rz, angles in degrees, computed in
// single precision as the server does (so cos 90 deg reads -4.37114e-08, as in the captures).
SltMatrix simspark_local_rotation(float x_deg, float y_deg, float z_deg);

enum class MonitorMessageKind : std::uint8_t { FullState, Update };

// Writes the messages for one monitor client. Keeps what that client has been sent: the matrix
// last written for every transform node (the 0.005 rule compares against it) and the game-state
// items already sent (team names once, half/scores/play mode when they change).
class MonitorWriter {
 public:
  // Writes one message into out (replacing its content). A full state when full_state is set,
  // on the first call, and whenever the scene's structure changed since the last message (a
  // robot created, removed or initialised), as the server resends the whole scene when its
  // graph changes; otherwise an update.
  MonitorMessageKind write(const MonitorSnapshot& snapshot, bool full_state, std::string& out);

  // Number of SLT matrices the last message carried (all of them in a full state).
  std::size_t last_matrix_count() const { return last_matrix_count_; }

 private:
  struct RobotKey {
    int robot_type = 0;
    int unum = 0;
    std::optional<protocol::TeamSide> side;
    friend bool operator==(const RobotKey&, const RobotKey&) = default;
  };
  struct Sent {
    bool team_left = false;
    bool team_right = false;
    std::optional<int> half;
    std::optional<int> score_left;
    std::optional<int> score_right;
    std::optional<protocol::PlayMode> play_mode;
  };

  bool structure_changed(const MonitorSnapshot& snapshot) const;
  void write_header(const MonitorGame& game, bool full_state, std::string& out);

  std::vector<RobotKey> structure_;
  std::vector<SltMatrix> sent_matrix_;  // per transform node, in scene order
  Sent sent_;
  std::string load_buffer_;  // scratch for mesh names
  bool started_ = false;
  std::size_t last_matrix_count_ = 0;
};

}  // namespace strider::sim
