#include "strider/protocol/perception_writer.hpp"

#include "strider/common/frames.hpp"
#include "strider/common/units.hpp"

namespace strider::protocol {

namespace {

using sexp::Error;
using sexp::ErrorCode;
using sexp::kOk;
using sexp::Writer;

constexpr int kDecimals = 2;  // the server prints every number with %.2f

void vec3(Writer& w, std::string_view name, const Eigen::Vector3d& v) {
  w.space().open(name).number(v.x(), kDecimals).number(v.y(), kDecimals).number(v.z(), kDecimals).close();
}

void polar(Writer& w, const Polar& p) {
  w.space()
      .open("pol")
      .number(p.distance_m, kDecimals)
      .number(rad_to_deg(p.horizontal_rad), kDecimals)
      .number(rad_to_deg(p.vertical_rad), kDecimals)
      .close();
}

void hinge(Writer& w, const Perception& p, JointId j) {
  if (!p.joint_present[index(j)]) return;
  w.open("HJ").space().open("n").atom(names(j).perceptor).close();
  w.space().open("ax").number(rad_to_deg(p.joint_angle_rad[index(j)]), kDecimals).close().close();
}

void force(Writer& w, const Perception& p, FootSensor s) {
  const FootContact& f = p.foot_contact(s);
  if (!f.contact) return;
  w.open("FRP").space().open("n").atom(kFootSensorNames[static_cast<std::size_t>(s)]).close();
  vec3(w, "c", to_simspark_body(f.foot_p_contact_m));
  vec3(w, "f", to_simspark_body(f.force_n));
  w.close();
}

void game_state(Writer& w, const GameState& g) {
  w.open("GS");
  if (g.unum) w.space().open("unum").integer(*g.unum).close();
  if (g.team_side) w.space().open("team").atom(*g.team_side == TeamSide::Left ? "left" : "right").close();
  w.space().open("sl").integer(g.score_left).close();
  w.space().open("sr").integer(g.score_right).close();
  w.space().open("t").number(g.game_time_s, kDecimals).close();
  w.space().open("pm").atom(play_mode_name(g.play_mode)).close();
  w.close();
}

void seen_item(Writer& w, const Vision& v, SeenRef ref) {
  switch (ref.kind) {
    case SeenKind::Landmark:
      if (ref.index >= kLandmarkCount || !v.landmark_seen[ref.index]) return;
      w.space().open(kLandmarkNames[ref.index]);
      polar(w, v.landmark[ref.index]);
      w.close();
      return;
    case SeenKind::Ball:
      if (!v.ball_seen) return;
      w.space().open("B");
      polar(w, v.ball);
      w.close();
      return;
    case SeenKind::Player: {
      if (ref.index >= v.player_count) return;
      const SeenPlayer& pl = v.players[ref.index];
      w.space().open("P");
      if (!pl.team.empty()) w.space().open("team").atom(pl.team.view()).close();
      if (pl.id) w.space().open("id").integer(*pl.id).close();
      for (std::size_t b = 0; b < kBodyPartCount; ++b) {
        if (!pl.part_seen[b]) continue;
        w.space().open(kBodyPartNames[b]);
        polar(w, pl.part[b]);
        w.close();
      }
      w.close();
      return;
    }
    case SeenKind::Line:
      if (ref.index >= v.line_count) return;
      w.space().open("L");
      polar(w, v.lines[ref.index].begin);
      polar(w, v.lines[ref.index].end);
      w.close();
      return;
  }
}

// The server's order when the message order is not known: it lists the landmarks (in the order
// the captures show: F1L before F1R; G2R, G1R, F1R, F2R), then the ball, the players, the lines.
constexpr std::array<Landmark, kLandmarkCount> kDefaultLandmarkOrder{
    Landmark::G2L, Landmark::G1L, Landmark::F1L, Landmark::F2L,
    Landmark::G2R, Landmark::G1R, Landmark::F1R, Landmark::F2R};

void ground_truth(Writer& w, const Perception& p, bool inside) {
  if (p.world_p_torso_m) {
    if (inside) w.space();
    w.open("mypos")
        .number(p.world_p_torso_m->x(), kDecimals)
        .number(p.world_p_torso_m->y(), kDecimals)
        .number(p.world_p_torso_m->z(), kDecimals)
        .close();
  }
  if (p.world_yaw_rad) {
    if (inside) w.space();
    w.open("myorien").number(rad_to_deg(*p.world_yaw_rad), kDecimals).close();
  }
}

void vision(Writer& w, const Perception& p) {
  const Vision& v = p.vision;
  w.open("See");
  const std::size_t header_end = w.size();
  if (v.order_count > 0) {
    for (std::size_t i = 0; i < v.order_count && i < kMaxSeenItems; ++i) seen_item(w, v, v.order[i]);
  } else {
    for (Landmark l : kDefaultLandmarkOrder) seen_item(w, v, {SeenKind::Landmark, static_cast<std::uint8_t>(l)});
    seen_item(w, v, {SeenKind::Ball, 0});
    for (std::size_t i = 0; i < v.player_count; ++i) seen_item(w, v, {SeenKind::Player, static_cast<std::uint8_t>(i)});
    for (std::size_t i = 0; i < v.line_count; ++i) seen_item(w, v, {SeenKind::Line, static_cast<std::uint8_t>(i)});
  }
  ground_truth(w, p, true);
  // The server writes "(See " even when nothing is seen: "(See )".
  if (w.size() == header_end) w.space();
  w.close();
}

void hear(Writer& w, const HeardMessage& h) {
  w.open("hear");
  if (!h.team.empty()) w.atom(h.team.view());
  w.number(h.game_time_s, kDecimals);
  if (h.direction_rad) {
    w.number(rad_to_deg(*h.direction_rad), kDecimals);
  } else {
    w.atom("self");
  }
  w.atom(h.message.view()).close();
}

}  // namespace

Error write_perception(const Perception& p, Writer& w) {
  if (p.has_time) w.open("time").space().open("now").number(p.sim_time_s, kDecimals).close().close();
  if (p.has_game_state) game_state(w, p.game);
  if (p.has_gyro) {
    const Eigen::Vector3d rt = to_simspark_body(p.gyro_rad_s);
    w.open("GYR").space().open("n").atom("torso").close();
    w.space().open("rt")
        .number(rad_to_deg(rt.x()), kDecimals)
        .number(rad_to_deg(rt.y()), kDecimals)
        .number(rad_to_deg(rt.z()), kDecimals)
        .close()
        .close();
  }
  if (p.has_accel) {
    w.open("ACC").space().open("n").atom("torso").close();
    vec3(w, "a", to_simspark_body(p.accel_m_s2));
    w.close();
  }
  hinge(w, p, JointId::HeadYaw);
  hinge(w, p, JointId::HeadPitch);
  if (p.vision.present) vision(w, p);
  for (JointId j : arm_joints(Side::Right)) hinge(w, p, j);
  for (JointId j : arm_joints(Side::Left)) hinge(w, p, j);
  const auto right_leg = leg_joints(Side::Right);
  for (std::size_t i = 0; i < 5; ++i) hinge(w, p, right_leg[i]);
  force(w, p, FootSensor::RightFoot);
  hinge(w, p, right_leg[5]);
  force(w, p, FootSensor::RightToe);
  hinge(w, p, JointId::RToe);
  const auto left_leg = leg_joints(Side::Left);
  for (std::size_t i = 0; i < 5; ++i) hinge(w, p, left_leg[i]);
  force(w, p, FootSensor::LeftFoot);
  hinge(w, p, left_leg[5]);
  force(w, p, FootSensor::LeftToe);
  hinge(w, p, JointId::LToe);
  for (std::size_t i = 0; i < p.heard_count && i < kMaxHeard; ++i) hear(w, p.heard[i]);
  if (!p.vision.present) ground_truth(w, p, false);
  if (w.overflowed()) return Error{ErrorCode::TooLarge, w.size(), "perception does not fit the buffer"};
  return kOk;
}

}  // namespace strider::protocol
