#pragma once
// Perception: one decoded SimSpark perception message, in SI units and Strider's robot frame
// (x forward, y left, z up). Plain data, fixed capacity (no heap anywhere), so that decoding a
// message every 20 ms allocates nothing.
//
// Units at the boundary (see ../shared/simspark/FACTS.md): the server sends degrees and deg/s;
// everything here is rad and rad/s. GYR, ACC and FRP come in SimSpark's body frame (x right,
// y forward, z up) and are converted with strider::from_simspark_body (common/frames.hpp).
// Vision stays polar (distance, horizontal angle, vertical angle), as measured by the camera.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "strider/common/joints.hpp"
#include "strider/protocol/fixed_string.hpp"

namespace strider::protocol {

// ---------------------------------------------------------------------------------------------
// Game state

// The server's play modes (rcssserver3d's names, listed by play_mode_name()), in the server's
// order after Unknown: the server's play-mode number is value - BeforeKickOff (0 .. 20).
// Unknown: a name this version does not know (the decoder counts it).
enum class PlayMode : std::uint8_t {
  Unknown,
  BeforeKickOff,
  KickOffLeft, KickOffRight,
  PlayOn,
  KickInLeft, KickInRight,
  CornerKickLeft, CornerKickRight,
  GoalKickLeft, GoalKickRight,
  OffsideLeft, OffsideRight,
  GameOver,
  GoalLeft, GoalRight,
  FreeKickLeft, FreeKickRight,
  DirectFreeKickLeft, DirectFreeKickRight,
  PassLeft, PassRight,
};
inline constexpr std::size_t kPlayModeCount = 22;

// The server's spelling of each play mode, indexed by PlayMode ("KickOff_Left",
// "corner_kick_right", ...). Unknown has the name "unknown".
inline constexpr std::array<std::string_view, kPlayModeCount> kPlayModeNames{{
    "unknown",
    "BeforeKickOff",
    "KickOff_Left", "KickOff_Right",
    "PlayOn",
    "KickIn_Left", "KickIn_Right",
    "corner_kick_left", "corner_kick_right",
    "goal_kick_left", "goal_kick_right",
    "offside_left", "offside_right",
    "GameOver",
    "Goal_Left", "Goal_Right",
    "free_kick_left", "free_kick_right",
    "direct_free_kick_left", "direct_free_kick_right",
    "pass_left", "pass_right",
}};

constexpr std::string_view play_mode_name(PlayMode m) {
  return kPlayModeNames[static_cast<std::size_t>(m)];
}

// PlayMode::Unknown for a name the server table does not have.
constexpr PlayMode play_mode_from_name(std::string_view name) {
  for (std::size_t i = 1; i < kPlayModeCount; ++i)
    if (kPlayModeNames[i] == name) return static_cast<PlayMode>(i);
  return PlayMode::Unknown;
}

// The half of the field a team plays on (SimSpark's "left" team kicks towards +x).
enum class TeamSide : std::uint8_t { Left, Right };

inline constexpr std::size_t kTeamNameCapacity = 32;
using TeamName = FixedString<kTeamNameCapacity>;

struct GameState {
  double game_time_s = 0.0;             // (t ...): game time, frozen in BeforeKickOff
  PlayMode play_mode = PlayMode::Unknown;
  int score_left = 0;                   // (sl ...)
  int score_right = 0;                  // (sr ...)
  std::optional<int> unum;              // (unum N): sent once, after init
  std::optional<TeamSide> team_side;    // (team left|right): sent once, after init
};

// ---------------------------------------------------------------------------------------------
// Force resistance perceptors (FRP): feet and toes

enum class FootSensor : std::uint8_t { LeftFoot, RightFoot, LeftToe, RightToe };
inline constexpr std::size_t kFootSensorCount = 4;
// The server's names, indexed by FootSensor.
inline constexpr std::array<std::string_view, kFootSensorCount> kFootSensorNames{{"lf", "rf", "lf1", "rf1"}};

struct FootContact {
  bool contact = false;                              // FRP present: the foot/toe touches something
  Eigen::Vector3d foot_p_contact_m = Eigen::Vector3d::Zero();  // force-weighted contact point, foot frame (Strider axes)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();           // total contact force on the foot, foot frame (Strider axes)
};

// ---------------------------------------------------------------------------------------------
// Vision (See)

// One camera observation: distance from the camera, horizontal angle (+ = to the left),
// vertical angle (+ = up).
struct Polar {
  double distance_m = 0.0;
  double horizontal_rad = 0.0;
  double vertical_rad = 0.0;
};

// The fixed landmarks: corner flags and goal posts, with the server's names.
enum class Landmark : std::uint8_t { F1L, F1R, F2L, F2R, G1L, G1R, G2L, G2R };
inline constexpr std::size_t kLandmarkCount = 8;
inline constexpr std::array<std::string_view, kLandmarkCount> kLandmarkNames{
    {"F1L", "F1R", "F2L", "F2R", "G1L", "G1R", "G2L", "G2R"}};

// The body parts the server reports for a seen player, with its names.
enum class BodyPart : std::uint8_t { Head, RLowerArm, LLowerArm, RFoot, LFoot };
inline constexpr std::size_t kBodyPartCount = 5;
inline constexpr std::array<std::string_view, kBodyPartCount> kBodyPartNames{
    {"head", "rlowerarm", "llowerarm", "rfoot", "lfoot"}};

struct SeenPlayer {
  TeamName team;                              // (team NAME)
  std::optional<int> id;                      // (id N)
  std::array<Polar, kBodyPartCount> part{};   // indexed by BodyPart
  std::array<bool, kBodyPartCount> part_seen{};
};

// A field line seen by the camera: the two visible end points.
struct SeenLine {
  Polar begin;
  Polar end;
};

// What a See entry was, to keep the order of the message (used to re-emit a message exactly).
enum class SeenKind : std::uint8_t { Landmark, Ball, Player, Line };
struct SeenRef {
  SeenKind kind = SeenKind::Landmark;
  std::uint8_t index = 0;  // Landmark: Landmark value; Player: index in players; Line: in lines
};

inline constexpr std::size_t kMaxSeenPlayers = 24;  // 11 a side + spare
inline constexpr std::size_t kMaxSeenLines = 32;    // the field has 21 line segments visible at most
inline constexpr std::size_t kMaxSeenItems = kLandmarkCount + 1 + kMaxSeenPlayers + kMaxSeenLines;

struct Vision {
  bool present = false;  // a See perceptor was in this message (every 3rd cycle; may be empty)
  std::array<Polar, kLandmarkCount> landmark{};  // indexed by Landmark
  std::array<bool, kLandmarkCount> landmark_seen{};
  bool ball_seen = false;
  Polar ball;
  std::array<SeenPlayer, kMaxSeenPlayers> players{};
  std::size_t player_count = 0;
  std::array<SeenLine, kMaxSeenLines> lines{};
  std::size_t line_count = 0;
  // Entries in message order. A writer given order_count == 0 uses the server's usual order.
  // A message with more entries than order holds (repeated names) drops the order:
  // order_overflowed is set and order_count is 0.
  std::array<SeenRef, kMaxSeenItems> order{};
  std::size_t order_count = 0;
  bool order_overflowed = false;
  std::uint32_t overflow_count = 0;  // players/lines dropped because the arrays were full
};

// ---------------------------------------------------------------------------------------------
// Hear

inline constexpr std::size_t kHearCapacity = 64;  // say allows 20; a longer heard text is cut and counted
inline constexpr std::size_t kMaxHeard = 4;

struct HeardMessage {
  TeamName team;                        // the sender's team (as sent by the server)
  double game_time_s = 0.0;             // when it was said
  std::optional<double> direction_rad;  // direction of the speaker; nullopt: "self" (our own message)
  FixedString<kHearCapacity> message;
};

// ---------------------------------------------------------------------------------------------
// Decode counters

struct DecodeCounters {
  std::uint32_t unknown_perceptors = 0;  // top-level entries with a name the decoder does not know (skipped)
  std::uint32_t unknown_joints = 0;      // HJ with an unknown joint name (skipped)
  std::uint32_t unknown_names = 0;       // unknown sub-entries (FRP name, See object, body part, play mode)
  std::uint32_t truncated_texts = 0;     // team names / heard messages longer than their buffers
  std::uint32_t dropped = 0;             // entries dropped because a fixed array was full (vision, hear)
  // Seen objects skipped for a number that is not finite: rcssserver3d now and then prints one
  // in a See (seen in the omni scenario on rcssserver3d-sync); the rest of the perception stands.
  std::uint32_t bad_seen_numbers = 0;
};

// ---------------------------------------------------------------------------------------------

struct Perception {
  double sim_time_s = 0.0;  // (time (now T)): server simulation time, arbitrary origin
  bool has_time = false;

  GameState game;
  bool has_game_state = false;

  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();   // torso angular velocity, torso frame (Strider axes)
  bool has_gyro = false;
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();   // torso accelerometer (+9.81 on z at rest), torso frame
  bool has_accel = false;

  JointArray<double> joint_angle_rad{};  // HJ, indexed by JointId
  JointArray<bool> joint_present{};      // which HJ were in the message

  std::array<FootContact, kFootSensorCount> foot{};  // indexed by FootSensor

  Vision vision;

  std::array<HeardMessage, kMaxHeard> heard{};
  std::size_t heard_count = 0;

  std::optional<Eigen::Vector3d> world_p_torso_m;  // (mypos x y z): ground truth, field frame, when enabled
  std::optional<double> world_yaw_rad;             // (myorien deg): ground-truth yaw, when enabled

  DecodeCounters counters;

  const FootContact& foot_contact(FootSensor s) const { return foot[static_cast<std::size_t>(s)]; }
  FootContact& foot_contact(FootSensor s) { return foot[static_cast<std::size_t>(s)]; }
  double joint_angle(JointId j) const { return joint_angle_rad[index(j)]; }
};

}  // namespace strider::protocol
