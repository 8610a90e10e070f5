#pragma once
// The embedded simulator's perceptors: the ODE state turned into a protocol::Perception, one
// function per perceptor of rcssserver3d 0.7.3's NAO (nao_hetero.rsg and the sources named at
// each function). Each reads the ODE ids and values it needs and writes its part of the
// Perception; the world decides when each runs. The vision perceptor is vision.hpp's Camera.
//
// Internal to the sim library (its signatures carry ODE types; only this stage sees ODE).
// Frames: ODE's world; SimSpark's body axes (x right, y forward, z up) inside, the Perception's
// Strider axes (from_simspark_body) on output. Units SI: m, s, rad, N.

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include <Eigen/Core>
#include <ode/ode.h>

#include "strider/common/joints.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/robot/robot_model.hpp"

namespace strider::sim {

// ODE's vectors (dVector3) and rotations (dMatrix3, rows padded to 4) as Eigen values.
inline Eigen::Vector3d to_vec(const dReal* v) { return {v[0], v[1], v[2]}; }
inline Eigen::Matrix3d to_mat(const dReal* r) {
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

// ---- GameStatePerceptor (and the server's time) -------------------------------------------------
// (time (now t)) and (GS (unum N) (team left|right) (t T) (pm MODE) (sl L) (sr R)): the
// simulation time, the game time (frozen in BeforeKickOff and GameOver), the play mode and the
// score every cycle; the uniform number and the side once, in the first perception after init.
struct GameClock {
  double sim_time_s = 0.0;
  double game_time_s = 0.0;
  protocol::PlayMode play_mode = protocol::PlayMode::Unknown;
  int score_left = 0;
  int score_right = 0;
};
// announce: this perception is the first after an admitted init (then unum and side are sent).
void game_state_perceptor(const GameClock& clock, bool announce, int unum, std::optional<protocol::TeamSide> side,
                          protocol::Perception& p);

// ---- GyroRatePerceptor ----------------------------------------------------------------------------
// (GYR (n torso) (rt x y z)): the torso's angular velocity R^T w in the torso frame, after the
// step (the server's degrees per second; rad/s here).
void gyro_rate_perceptor(dBodyID torso, protocol::Perception& p);

// ---- Accelerometer --------------------------------------------------------------------------------
// (ACC (n torso) (a x y z)): (v - v_last) / dt - g in the torso frame, sampled in
// PrePhysicsUpdate, before the step, so one step late; reported after the step in m/s^2.
struct AccelerometerState {
  Eigen::Vector3d world_v_last_m_s = Eigen::Vector3d::Zero();  // torso velocity at the last sample
  Eigen::Vector3d torso_a_ss_m_s2 = Eigen::Vector3d::Zero();   // the last sample, torso frame, SimSpark axes
};
// world_g_m_s2: the world's gravity (the server's float value).
void accelerometer_sample(dBodyID torso, double dt_s, const Eigen::Vector3d& world_g_m_s2, AccelerometerState& s);
void accelerometer_perceptor(const AccelerometerState& s, protocol::Perception& p);

// ---- HingePerceptor -------------------------------------------------------------------------------
// (HJ (n NAME) (ax A)): each hinge's ODE angle after the step (the server's degrees; rad here).
// A joint the robot type lacks (null id) is not sent.
void hinge_perceptors(const std::array<dJointID, kJointCount>& hinges, protocol::Perception& p);

// ---- ForceResistancePerceptor ---------------------------------------------------------------------
// (FRP (n lf) (c x y z) (f x y z)): TouchPerceptorHandler gives the contact joints of a foot or
// toe collider feedback; the sensor sums f1 (the force on the foot) and weights the contact
// points (from collision, before the step) by |f1|; both are expressed in the foot body's frame
// after the step. While the foot is frozen (feedback all zero) it repeats its last values; a
// cycle without contacts sends nothing and forgets them.
inline constexpr std::size_t kMaxFrpContacts = 32;
// The body each FRP is fixed to, indexed by FootSensor.
inline constexpr std::array<robot::BodyId, protocol::kFootSensorCount> kFrpBody{
    robot::BodyId::LFoot, robot::BodyId::RFoot, robot::BodyId::LToe, robot::BodyId::RToe};

// One FRP's contacts of this cycle (filled during collision), and its last values.
struct FrpAccumulator {
  std::array<Eigen::Vector3d, kMaxFrpContacts> world_p_contact_m{};
  std::array<const dJointFeedback*, kMaxFrpContacts> feedback{};
  std::size_t count = 0;
  Eigen::Vector3d last_center_ss = Eigen::Vector3d::Zero();  // foot frame, SimSpark axes
  Eigen::Vector3d last_force_ss = Eigen::Vector3d::Zero();   // foot frame, SimSpark axes

  void clear() { count = 0; }
  // A contact joint of the sensor's collider: its point (world) and its feedback, read after the step.
  void add(const dReal* world_p_m, const dJointFeedback* fb) {
    if (count >= kMaxFrpContacts) return;
    world_p_contact_m[count] = to_vec(world_p_m);
    feedback[count] = fb;
    ++count;
  }
};
// present: the robot type has this sensor; foot: the body it is fixed to (kFrpBody).
void force_resistance_perceptor(bool present, dBodyID foot, FrpAccumulator& acc, protocol::FootContact& fc);

// ---- HearPerceptor --------------------------------------------------------------------------------
// (hear TEAM T self MSG) / (hear TEAM T DIR MSG): the says of this cycle. One's own message comes
// back as "self"; of the others at most one per team and cycle is heard, from at most 50 m
// (head to head), with the direction of the speaker's head in the listener's head frame (0
// straight ahead, + to the left, in (-pi, pi]).
struct Said {
  std::size_t robot = 0;  // the speaker's index
  protocol::SayText text;
};
struct Speaker {
  const protocol::TeamName* team = nullptr;
  std::optional<protocol::TeamSide> side;
  dBodyID head = nullptr;
};
// speakers: every robot of the world, indexed as Said::robot (the listener among them).
void hear_perceptor(std::size_t listener, std::span<const Said> said, std::span<const Speaker> speakers,
                    double game_time_s, protocol::Perception& p);

}  // namespace strider::sim
