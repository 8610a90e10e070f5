// The embedded simulator's perceptors (perceptors.hpp): what each of rcssserver3d's sends, from
// the ODE state. The sources: GameStatePerceptor, GyroRatePerceptor, Accelerometer,
// HingePerceptor, ForceResistancePerceptor with TouchPerceptorHandler, HearPerceptor with
// SayEffector.
#include "perceptors.hpp"

#include <cmath>
#include <numbers>

#include "strider/common/frames.hpp"

namespace strider::sim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// HearPerceptor: a say is heard from at most this far (head to head).
constexpr double kHearDistance_m = 50.0;

}  // namespace

void game_state_perceptor(const GameClock& clock, bool announce, int unum, std::optional<protocol::TeamSide> side,
                          protocol::Perception& p) {
  p.has_time = true;
  p.sim_time_s = clock.sim_time_s;
  p.has_game_state = true;
  p.game.game_time_s = clock.game_time_s;
  p.game.play_mode = clock.play_mode;
  p.game.score_left = clock.score_left;
  p.game.score_right = clock.score_right;
  if (announce) {
    p.game.unum = unum;
    p.game.team_side = side;
  } else {
    p.game.unum.reset();
    p.game.team_side.reset();
  }
}

void gyro_rate_perceptor(dBodyID torso, protocol::Perception& p) {
  const Mat3 torso_R = to_mat(dBodyGetRotation(torso));
  p.has_gyro = true;
  p.gyro_rad_s = from_simspark_body(torso_R.transpose() * to_vec(dBodyGetAngularVel(torso)));
}

void accelerometer_sample(dBodyID torso, double dt_s, const Vec3& world_g_m_s2, AccelerometerState& s) {
  const Vec3 v = to_vec(dBodyGetLinearVel(torso));
  const Vec3 acc_world = (v - s.world_v_last_m_s) / dt_s - world_g_m_s2;
  s.torso_a_ss_m_s2 = to_mat(dBodyGetRotation(torso)).transpose() * acc_world;
  s.world_v_last_m_s = v;
}

void accelerometer_perceptor(const AccelerometerState& s, protocol::Perception& p) {
  p.has_accel = true;
  p.accel_m_s2 = from_simspark_body(s.torso_a_ss_m_s2);
}

void hinge_perceptors(const std::array<dJointID, kJointCount>& hinges, protocol::Perception& p) {
  p.joint_present.fill(false);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (!hinges[j]) continue;
    p.joint_present[j] = true;
    p.joint_angle_rad[j] = dJointGetHingeAngle(hinges[j]);
  }
}

void force_resistance_perceptor(bool present, dBodyID foot, FrpAccumulator& acc, protocol::FootContact& fc) {
  if (!present || acc.count == 0) {
    acc.last_center_ss.setZero();
    acc.last_force_ss.setZero();
    fc = protocol::FootContact{};
    return;
  }
  Vec3 force = Vec3::Zero();
  Vec3 center = Vec3::Zero();
  double sum = 0.0;
  for (std::size_t c = 0; c < acc.count; ++c) {
    const Vec3 f = to_vec(acc.feedback[c]->f1);
    force += f;
    const double len = f.norm();
    center += acc.world_p_contact_m[c] * len;
    sum += len;
  }
  if (sum != 0.0) {  // zero while the body is disabled: keep the last values
    const Mat3 foot_R = to_mat(dBodyGetRotation(foot));
    acc.last_center_ss = foot_R.transpose() * (center / sum - to_vec(dBodyGetPosition(foot)));
    acc.last_force_ss = foot_R.transpose() * force;
  }
  fc.contact = true;
  fc.foot_p_contact_m = from_simspark_body(acc.last_center_ss);
  fc.force_n = from_simspark_body(acc.last_force_ss);
}

void hear_perceptor(std::size_t listener, std::span<const Said> said, std::span<const Speaker> speakers,
                    double game_time_s, protocol::Perception& p) {
  p.heard_count = 0;
  const Speaker& me = speakers[listener];
  std::array<bool, 2> team_heard{};
  for (std::size_t s = 0; s < said.size() && p.heard_count < p.heard.size(); ++s) {
    const Speaker& speaker = speakers[said[s].robot];
    const std::size_t team_slot = speaker.side == protocol::TeamSide::Right ? 1 : 0;
    protocol::HeardMessage m;
    m.team = *speaker.team;
    m.game_time_s = game_time_s;
    m.message.assign(said[s].text.view());
    if (said[s].robot == listener) {
      m.direction_rad.reset();
    } else {
      if (team_heard[team_slot]) continue;  // one message per team and cycle
      const Vec3 rel = to_vec(dBodyGetPosition(speaker.head)) - to_vec(dBodyGetPosition(me.head));
      if (rel.norm() > kHearDistance_m) continue;
      const Vec3 local = to_mat(dBodyGetRotation(me.head)).transpose() * rel;
      m.direction_rad = std::atan2(local.y(), local.x()) - std::numbers::pi / 2.0;
      if (*m.direction_rad <= -std::numbers::pi) *m.direction_rad += 2.0 * std::numbers::pi;
      team_heard[team_slot] = true;
    }
    p.heard[p.heard_count++] = m;
  }
}

}  // namespace strider::sim
