#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "capture_files.hpp"
#include "strider/common/units.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider/protocol/perception_writer.hpp"

namespace strider::protocol {
namespace {

using strider::testing::read_lines;

// Decode every recorded perception, write it back as the server would, and compare byte for
// byte: the writer reproduces rcssserver3d's text from the decoded SI values.
TEST(PerceptionWriter, RoundTripsEveryRecordedPerceptionExactly) {
  PerceptionDecoder decoder;
  PerceptionWriter writer;
  Perception p;
  std::size_t lines_checked = 0, with_vision = 0, with_frp = 0, with_toes = 0, with_unum = 0;
  for (const auto& file : strider::testing::perception_files()) {
    const auto lines = read_lines(file);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      ASSERT_TRUE(decoder.decode(lines[i], p).ok());
      std::string_view out;
      ASSERT_TRUE(writer.write(p, out).ok());
      ASSERT_EQ(out, lines[i]) << file << ":" << i + 1;
      ++lines_checked;
      with_vision += p.vision.present;
      with_frp += p.foot_contact(FootSensor::LeftFoot).contact;
      with_toes += p.foot_contact(FootSensor::LeftToe).contact;
      with_unum += p.game.unum.has_value();
    }
  }
  EXPECT_EQ(lines_checked, 300u + 5u * 50u + 84u + 6u * 554u);
  EXPECT_GT(with_vision, 1000u);
  EXPECT_GT(with_frp, 3000u);
  EXPECT_GT(with_toes, 500u);
  EXPECT_GT(with_unum, 5u);
}

Perception standing() {
  Perception p;
  p.has_time = true;
  p.sim_time_s = 12.345;  // %.2f rounds the exact binary value: 12.35 or 12.34 as printf does
  p.has_game_state = true;
  p.game.game_time_s = 0.0;
  p.game.play_mode = PlayMode::BeforeKickOff;
  p.has_gyro = true;
  p.gyro_rad_s = {deg_to_rad(1.0), -deg_to_rad(2.0), -1e-5};
  p.has_accel = true;
  p.accel_m_s2 = {0.0, 0.0, 9.81};
  for (std::size_t j = 0; j < kJointCountNoToes; ++j) p.joint_present[j] = true;
  p.joint_angle_rad[index(JointId::LHipPitch)] = deg_to_rad(95.93);
  return p;
}

TEST(PerceptionWriter, WritesTheServersFormat) {
  Perception p = standing();
  p.game.unum = 3;
  p.game.team_side = TeamSide::Right;
  FootContact& lf = p.foot_contact(FootSensor::LeftFoot);
  lf.contact = true;
  lf.foot_p_contact_m = {0.01, -0.02, -0.01};  // Strider axes
  lf.force_n = {0.5, 0.0, 22.59};
  PerceptionWriter writer;
  std::string_view out;
  ASSERT_TRUE(writer.write(p, out).ok());
  char time_text[32];
  std::snprintf(time_text, sizeof time_text, "(time (now %.2f))", 12.345);
  const std::string expected_start = std::string(time_text) +
      "(GS (unum 3) (team right) (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))"
      "(GYR (n torso) (rt 2.00 1.00 -0.00))(ACC (n torso) (a -0.00 0.00 9.81))"
      "(HJ (n hj1) (ax 0.00))(HJ (n hj2) (ax 0.00))(HJ (n raj1) (ax 0.00))";
  EXPECT_EQ(out.substr(0, expected_start.size()), expected_start);
  EXPECT_NE(out.find("(HJ (n llj5) (ax 0.00))(FRP (n lf) (c 0.02 0.01 -0.01) (f -0.00 0.50 22.59))(HJ (n llj6) (ax 0.00))"),
            std::string_view::npos)
      << out;
  EXPECT_NE(out.find("(HJ (n llj3) (ax 95.93))"), std::string_view::npos);
  EXPECT_EQ(out.find("See"), std::string_view::npos);
  EXPECT_EQ(out.find("(FRP (n rf)"), std::string_view::npos) << "FRP only in contact";
  EXPECT_TRUE(out.ends_with("(HJ (n llj6) (ax 0.00))"));
}

TEST(PerceptionWriter, VisionInTheServersOrderWhenNoOrderIsGiven) {
  Perception p;
  p.vision.present = true;
  PerceptionWriter writer;
  std::string_view out;
  ASSERT_TRUE(writer.write(p, out).ok());
  EXPECT_EQ(out, "(See )");
  Vision& v = p.vision;
  v.landmark_seen[static_cast<std::size_t>(Landmark::F1R)] = true;
  v.landmark[static_cast<std::size_t>(Landmark::F1R)] = {18.72, deg_to_rad(-53.48), deg_to_rad(-5.06)};
  v.landmark_seen[static_cast<std::size_t>(Landmark::G2R)] = true;
  v.landmark[static_cast<std::size_t>(Landmark::G2R)] = {30.59, deg_to_rad(-17.24), deg_to_rad(0.53)};
  v.ball_seen = true;
  v.ball = {1.9, deg_to_rad(-0.36), deg_to_rad(-57.92)};
  v.player_count = 1;
  v.players[0].team.assign("Test");
  v.players[0].id = 1;
  v.players[0].part_seen[static_cast<std::size_t>(BodyPart::LLowerArm)] = true;
  v.players[0].part[static_cast<std::size_t>(BodyPart::LLowerArm)] = {0.19, deg_to_rad(34.4), deg_to_rad(-22.87)};
  v.players[0].part_seen[static_cast<std::size_t>(BodyPart::Head)] = true;
  v.players[0].part[static_cast<std::size_t>(BodyPart::Head)] = {0.5, 0.0, 0.0};
  v.line_count = 1;
  v.lines[0] = {{1.9, deg_to_rad(-0.35), deg_to_rad(-59.85)}, {11.14, deg_to_rad(0.21), deg_to_rad(-8.26)}};
  p.heard_count = 1;
  p.heard[0].team.assign("Strider");
  p.heard[0].game_time_s = 12.3;
  p.heard[0].message.assign("HELLO");
  ASSERT_TRUE(writer.write(p, out).ok());
  EXPECT_EQ(out,
            "(See (G2R (pol 30.59 -17.24 0.53)) (F1R (pol 18.72 -53.48 -5.06)) (B (pol 1.90 -0.36 -57.92)) "
            "(P (team Test) (id 1) (head (pol 0.50 0.00 0.00)) (llowerarm (pol 0.19 34.40 -22.87))) "
            "(L (pol 1.90 -0.35 -59.85) (pol 11.14 0.21 -8.26)))(hear Strider 12.30 self HELLO)");
  // And what it writes decodes to the same values.
  PerceptionDecoder decoder;
  Perception q;
  ASSERT_TRUE(decoder.decode(out, q).ok());
  EXPECT_EQ(q.vision.players[0].team.view(), "Test");
  EXPECT_EQ(q.vision.ball.distance_m, 1.9);
  EXPECT_EQ(q.heard[0].message.view(), "HELLO");
}

TEST(PerceptionWriter, OverflowIsAnErrorNotAnOverrun) {
  Perception p = standing();
  std::array<char, 100> small{};
  sexp::Writer w(small);
  const auto err = write_perception(p, w);
  EXPECT_EQ(err.code, sexp::ErrorCode::TooLarge);
  EXPECT_LE(w.size(), small.size());
}

TEST(PerceptionWriter, DoesNotAllocate) {
  PerceptionDecoder decoder;
  PerceptionWriter writer;
  Perception p;
  const auto lines = read_lines(strider::testing::simspark_dir() / "captures" / "perception_50_type4_toes.txt");
  std::string_view out;
  for (const auto& line : lines) ASSERT_TRUE(decoder.decode(line, p).ok() && writer.write(p, out).ok());
  const strider::testing::AllocationCounter counter;
  for (const auto& line : lines) {
    if (!decoder.decode(line, p).ok() || !writer.write(p, out).ok()) break;
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace strider::protocol
