#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "capture_files.hpp"
#include "strider/common/units.hpp"
#include "strider/protocol/perception_decoder.hpp"

namespace strider::protocol {
namespace {

namespace fs = std::filesystem;
using strider::testing::read_lines;
using strider::testing::simspark_dir;

Perception decode_ok(std::string_view text) {
  PerceptionDecoder decoder;
  Perception p;
  const auto err = decoder.decode(text, p);
  EXPECT_TRUE(err.ok()) << err.message << " at " << err.offset;
  return p;
}

std::string line_of(const fs::path& file, std::size_t line_number) {
  const auto lines = read_lines(file);
  EXPECT_GE(lines.size(), line_number);
  return lines.at(line_number - 1);
}

// ---------------------------------------------------------------------------------------------
// Every recorded perception

TEST(PerceptionDecoder, DecodesEveryRecordedPerception) {
  PerceptionDecoder decoder;
  Perception p;
  const auto files = strider::testing::perception_files();
  ASSERT_EQ(files.size(), 13u);  // 6 captures/perception_*, 1 joint_moving_*, 6 dynamic
  for (const auto& file : files) {
    const auto lines = read_lines(file);
    ASSERT_FALSE(lines.empty()) << file;
    const bool toes = file.string().find("type4") != std::string::npos;
    std::size_t with_vision = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto err = decoder.decode(lines[i], p);
      ASSERT_TRUE(err.ok()) << file << ":" << i + 1 << ": " << err.message << " at byte " << err.offset;
      EXPECT_TRUE(p.has_time && p.has_game_state && p.has_gyro && p.has_accel) << file << ":" << i + 1;
      EXPECT_EQ(p.counters.unknown_perceptors, 0u);
      EXPECT_EQ(p.counters.unknown_joints, 0u);
      EXPECT_EQ(p.counters.unknown_names, 0u) << file << ":" << i + 1;
      EXPECT_EQ(p.counters.dropped, 0u);
      EXPECT_NE(p.game.play_mode, PlayMode::Unknown);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        const bool is_toe = joint_at(j) == JointId::LToe || joint_at(j) == JointId::RToe;
        EXPECT_EQ(p.joint_present[j], !is_toe || toes) << file << ":" << i + 1 << " " << kJointNames[j].perceptor;
      }
      if (!toes) {
        EXPECT_FALSE(p.foot_contact(FootSensor::LeftToe).contact);
        EXPECT_FALSE(p.foot_contact(FootSensor::RightToe).contact);
      }
      with_vision += p.vision.present ? 1 : 0;
    }
    // Vision comes every third cycle.
    EXPECT_NEAR(static_cast<double>(with_vision), lines.size() / 3.0, 1.0) << file;
  }
}

// ---------------------------------------------------------------------------------------------
// Exact spot checks, one recorded line per file (values read from the raw text).

struct SpotCheck {
  std::string file;
  std::size_t line;
  double sim_time_s;
  double game_time_s;
  std::array<double, 3> gyr_deg_s;  // as sent: SimSpark axes (x right, y forward, z up)
  std::array<double, 3> acc;        // as sent
  FootSensor frp;
  std::array<double, 3> frp_f;      // as sent
  JointId joint;
  double joint_deg;
  bool unum_sent;
};

TEST(PerceptionDecoder, SpotChecksPerCaptureFile) {
  const std::vector<SpotCheck> checks = {
      {"perception_300_nao_hetero_type0.txt", 6, 2465.84, 0.00, {0.19, -0.00, 0.00}, {0.00, -0.00, 0.02},
       FootSensor::RightFoot, {0.00, -0.10, 106.87}, JointId::LHipPitch, 0.00, false},
      {"perception_300_nao_hetero_type0.txt", 3, 2465.78, 0.00, {-0.00, 0.00, -0.00}, {-0.00, -0.00, 29.42},
       FootSensor::LeftFoot, {0.00, 0.00, 0.00}, JointId::HeadYaw, -0.00, true},
      {"perception_50_nao_rsg_noarg.txt", 6, 11830.68, 300.01, {0.19, -0.00, 0.00}, {0.00, -0.00, 0.02},
       FootSensor::LeftFoot, {-0.00, -0.10, 106.87}, JointId::LShoulderPitch, -0.00, false},
      {"perception_50_type1.txt", 3, 11979.43, 300.01, {0.07, -0.00, 0.00}, {-0.00, -0.00, 29.42},
       FootSensor::RightFoot, {-0.00, -0.04, 69.67}, JointId::RKnee, 0.00, true},
      {"perception_50_type2.txt", 6, 12124.49, 300.01, {0.19, 0.00, 0.00}, {0.00, -0.00, 0.02},
       FootSensor::LeftFoot, {0.00, -0.10, 106.87}, JointId::HeadYaw, 0.00, false},
      {"perception_50_type3.txt", 7, 12313.24, 300.01, {-0.08, 0.00, 0.00}, {0.00, 0.00, -0.02},
       FootSensor::RightFoot, {0.00, 0.07, 0.49}, JointId::HeadYaw, 0.00, false},
      {"perception_50_type4_toes.txt", 6, 12475.92, 300.01, {0.53, 0.00, 0.00}, {0.00, -0.00, 0.02},
       FootSensor::LeftToe, {-0.00, -0.14, 32.22}, JointId::LToe, 0.00, false},
      {"joint_moving_he1_1rads.txt", 47, 3479.55, 0.00, {0.06, -0.07, 0.81}, {0.00, 0.00, 9.81},
       FootSensor::LeftFoot, {-0.02, 1.55, 24.60}, JointId::HeadYaw, 44.69, false},
  };
  for (const auto& c : checks) {
    SCOPED_TRACE(c.file + ":" + std::to_string(c.line));
    const std::string text = line_of(simspark_dir() / "captures" / c.file, c.line);
    const Perception p = decode_ok(text);
    EXPECT_EQ(p.sim_time_s, c.sim_time_s);
    EXPECT_EQ(p.game.game_time_s, c.game_time_s);
    EXPECT_EQ(p.game.play_mode, PlayMode::BeforeKickOff);
    EXPECT_EQ(p.game.score_left, 0);
    EXPECT_EQ(p.game.score_right, 0);
    EXPECT_EQ(p.game.unum.has_value(), c.unum_sent);
    EXPECT_EQ(p.game.team_side.has_value(), c.unum_sent);
    if (c.unum_sent) {
      EXPECT_EQ(*p.game.unum, 1);
      EXPECT_EQ(*p.game.team_side, TeamSide::Left);
    }
    // Strider axes: x forward = SimSpark y, y left = -SimSpark x, z up.
    EXPECT_EQ(p.gyro_rad_s.x(), deg_to_rad(c.gyr_deg_s[1]));
    EXPECT_EQ(p.gyro_rad_s.y(), -deg_to_rad(c.gyr_deg_s[0]));
    EXPECT_EQ(p.gyro_rad_s.z(), deg_to_rad(c.gyr_deg_s[2]));
    EXPECT_EQ(p.accel_m_s2.x(), c.acc[1]);
    EXPECT_EQ(p.accel_m_s2.y(), -c.acc[0]);
    EXPECT_EQ(p.accel_m_s2.z(), c.acc[2]);
    const FootContact& f = p.foot_contact(c.frp);
    if (c.frp_f[2] != 0.0) {
      ASSERT_TRUE(f.contact);
      EXPECT_EQ(f.force_n.x(), c.frp_f[1]);
      EXPECT_EQ(f.force_n.y(), -c.frp_f[0]);
      EXPECT_EQ(f.force_n.z(), c.frp_f[2]);
    } else {
      EXPECT_FALSE(f.contact) << "no FRP in this message: the feet touch nothing";
    }
    EXPECT_TRUE(p.joint_present[index(c.joint)]);
    EXPECT_EQ(p.joint_angle(c.joint), deg_to_rad(c.joint_deg));
  }
}

TEST(PerceptionDecoder, VisionOfARecordedLine) {
  // perception_300 line 1: (See (F1L (pol 18.66 53.60 -5.20)) (F1R ...) (B (pol 1.90 -0.36 -57.92))
  // and 9 lines, the first (L (pol 1.90 -0.35 -59.85) (pol 11.14 0.21 -8.26)).
  const Perception p = decode_ok(line_of(simspark_dir() / "captures" / "perception_300_nao_hetero_type0.txt", 1));
  const Vision& v = p.vision;
  ASSERT_TRUE(v.present);
  EXPECT_TRUE(v.landmark_seen[static_cast<std::size_t>(Landmark::F1L)]);
  EXPECT_TRUE(v.landmark_seen[static_cast<std::size_t>(Landmark::F1R)]);
  EXPECT_FALSE(v.landmark_seen[static_cast<std::size_t>(Landmark::G1R)]);
  const Polar& f1l = v.landmark[static_cast<std::size_t>(Landmark::F1L)];
  EXPECT_EQ(f1l.distance_m, 18.66);
  EXPECT_EQ(f1l.horizontal_rad, deg_to_rad(53.60));
  EXPECT_EQ(f1l.vertical_rad, deg_to_rad(-5.20));
  ASSERT_TRUE(v.ball_seen);
  EXPECT_EQ(v.ball.distance_m, 1.90);
  EXPECT_EQ(v.ball.horizontal_rad, deg_to_rad(-0.36));
  EXPECT_EQ(v.ball.vertical_rad, deg_to_rad(-57.92));
  EXPECT_EQ(v.player_count, 0u);
  ASSERT_EQ(v.line_count, 9u);
  EXPECT_EQ(v.lines[0].begin.distance_m, 1.90);
  EXPECT_EQ(v.lines[0].end.distance_m, 11.14);
  EXPECT_EQ(v.lines[0].end.vertical_rad, deg_to_rad(-8.26));
  EXPECT_EQ(v.order_count, 12u);
  EXPECT_EQ(v.order[2].kind, SeenKind::Ball);

  // A line with a seen player: (P (team Test) (id 1) (rlowerarm (pol ...)) (llowerarm (pol ...))).
  PerceptionDecoder decoder;
  Perception q;
  for (const auto& line : read_lines(simspark_dir() / "captures" / "joint_moving_he1_1rads.txt")) {
    ASSERT_TRUE(decoder.decode(line, q).ok());
    if (q.vision.player_count > 0) break;
  }
  ASSERT_EQ(q.vision.player_count, 1u);
  const SeenPlayer& pl = q.vision.players[0];
  EXPECT_EQ(pl.team.view(), "Test");
  ASSERT_TRUE(pl.id.has_value());
  EXPECT_EQ(*pl.id, 1);
  EXPECT_TRUE(pl.part_seen[static_cast<std::size_t>(BodyPart::LLowerArm)]);
  EXPECT_FALSE(pl.part_seen[static_cast<std::size_t>(BodyPart::Head)]);
  EXPECT_GT(pl.part[static_cast<std::size_t>(BodyPart::LLowerArm)].distance_m, 0.1);
}

// ---------------------------------------------------------------------------------------------
// Against the CSV columns of the dynamic recordings (the same server strings, split by another
// tool): every row, every joint, gyro, accelerometer and FRP.

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double num(const std::string& s) { return std::stod(s); }

TEST(PerceptionDecoder, MatchesTheDynamicRecordingsCsv) {
  const fs::path dir = simspark_dir() / "reference" / "dynamic";
  std::size_t rows_checked = 0;
  for (const std::string name : {"arms_type0_k10", "squat_type0_k10", "squat_type4_k10", "step_gait_type0_k10",
                                 "sway_type0_k10", "sway_type2_k10"}) {
    SCOPED_TRACE(name);
    const auto csv = read_lines(dir / (name + ".csv"));
    const auto perceptions = read_lines(dir / (name + ".perceptions.txt"));
    ASSERT_EQ(csv.size(), perceptions.size() + 1);
    const auto header = split_csv(csv[0]);
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
    PerceptionDecoder decoder;
    Perception p;
    for (std::size_t r = 0; r < perceptions.size(); ++r) {
      const auto row = split_csv(csv[r + 1]);
      ASSERT_EQ(row.size(), header.size());
      ASSERT_TRUE(decoder.decode(perceptions[r], p).ok());
      EXPECT_EQ(p.game.game_time_s, num(row[col.at("t")]));
      EXPECT_EQ(p.game.play_mode, PlayMode::PlayOn);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        const std::string& cell = row[col.at(std::string(kJointNames[j].perceptor))];
        ASSERT_EQ(p.joint_present[j], !cell.empty()) << kJointNames[j].perceptor;
        if (!cell.empty()) {
          ASSERT_EQ(p.joint_angle_rad[j], deg_to_rad(num(cell))) << kJointNames[j].perceptor;
        }
      }
      ASSERT_EQ(p.gyro_rad_s.x(), deg_to_rad(num(row[col.at("gyr_y")])));
      ASSERT_EQ(p.gyro_rad_s.y(), -deg_to_rad(num(row[col.at("gyr_x")])));
      ASSERT_EQ(p.gyro_rad_s.z(), deg_to_rad(num(row[col.at("gyr_z")])));
      ASSERT_EQ(p.accel_m_s2.x(), num(row[col.at("acc_y")]));
      ASSERT_EQ(p.accel_m_s2.y(), -num(row[col.at("acc_x")]));
      ASSERT_EQ(p.accel_m_s2.z(), num(row[col.at("acc_z")]));
      for (std::size_t s = 0; s < kFootSensorCount; ++s) {
        const std::string prefix(kFootSensorNames[s]);
        const std::string& fz = row[col.at(prefix + "_fz")];
        const FootContact& f = p.foot[s];
        ASSERT_EQ(f.contact, !fz.empty()) << prefix << " row " << r;
        if (fz.empty()) continue;
        EXPECT_EQ(f.force_n.x(), num(row[col.at(prefix + "_fy")]));
        EXPECT_EQ(f.force_n.y(), -num(row[col.at(prefix + "_fx")]));
        EXPECT_EQ(f.force_n.z(), num(fz));
        EXPECT_EQ(f.foot_p_contact_m.x(), num(row[col.at(prefix + "_cy")]));
        EXPECT_EQ(f.foot_p_contact_m.y(), -num(row[col.at(prefix + "_cx")]));
        EXPECT_EQ(f.foot_p_contact_m.z(), num(row[col.at(prefix + "_cz")]));
      }
      ++rows_checked;
    }
  }
  EXPECT_EQ(rows_checked, 6u * 554u);
}

// ---------------------------------------------------------------------------------------------
// Frame convention, one axis at a time, from recorded motion: the torso pose of every row
// (exact, from the monitor) predicts what an accelerometer and a gyro with axes x forward,
// y left, z up must read; the decoded values must agree on each axis.

struct Row {
  Eigen::Vector3d world_p_torso;
  Eigen::Matrix3d world_R_torso;  // SimSpark torso axes: columns right, forward, up
};

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

TEST(PerceptionDecoder, AxesMatchRecordedTorsoMotion) {
  const fs::path dir = simspark_dir() / "reference" / "dynamic";
  const auto csv = read_lines(dir / "step_gait_type0_k10.csv");
  const auto perceptions = read_lines(dir / "step_gait_type0_k10.perceptions.txt");
  const auto header = split_csv(csv[0]);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  std::vector<Row> rows;
  const std::array<std::array<const char*, 3>, 3> r_names{{{"R11", "R12", "R13"}, {"R21", "R22", "R23"}, {"R31", "R32", "R33"}}};
  for (std::size_t r = 1; r < csv.size(); ++r) {
    const auto c = split_csv(csv[r]);
    Row row;
    row.world_p_torso = {num(c[col["x"]]), num(c[col["y"]]), num(c[col["z"]])};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        row.world_R_torso(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = num(c[col[r_names[i][j]]]);
    rows.push_back(row);
  }
  PerceptionDecoder decoder;
  Perception p;
  constexpr double dt = kCycle_s;
  std::array<std::vector<double>, 3> acc_expected, acc_decoded, gyr_expected, gyr_decoded;
  for (std::size_t k = 60; k + 2 < rows.size(); ++k) {
    ASSERT_TRUE(decoder.decode(perceptions[k], p).ok());
    const Eigen::Matrix3d& R = rows[k].world_R_torso;
    // Strider's torso axes in world coordinates, from their definition.
    const Eigen::Vector3d forward = R.col(1), left = -R.col(0), up = R.col(2);
    // Accelerometer: specific force (acceleration + g up); the server's ACC is two steps late.
    const Eigen::Vector3d a = (rows[k - 1].world_p_torso - 2.0 * rows[k - 2].world_p_torso + rows[k - 3].world_p_torso) / (dt * dt);
    const Eigen::Vector3d specific = a + Eigen::Vector3d(0, 0, kGravity_m_s2);
    // Gyro: angular velocity from the central difference of the orientation.
    const Eigen::Matrix3d dR = rows[k + 1].world_R_torso * rows[k - 1].world_R_torso.transpose();
    const Eigen::Matrix3d W = (dR - dR.transpose()) / (2.0 * 2.0 * dt);
    const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
    const std::array<Eigen::Vector3d, 3> axes{forward, left, up};
    for (std::size_t i = 0; i < 3; ++i) {
      acc_expected[i].push_back(axes[i].dot(specific));
      acc_decoded[i].push_back(p.accel_m_s2[static_cast<Eigen::Index>(i)]);
      gyr_expected[i].push_back(axes[i].dot(omega));
      gyr_decoded[i].push_back(p.gyro_rad_s[static_cast<Eigen::Index>(i)]);
    }
  }
  const char* axis_names[] = {"x forward", "y left", "z up"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GT(correlation(acc_expected[i], acc_decoded[i]), 0.99) << "accelerometer " << axis_names[i];
    EXPECT_GT(correlation(gyr_expected[i], gyr_decoded[i]), 0.7) << "gyro " << axis_names[i];
  }
  // Rolling about the forward axis dominates this gait: the gyro's x is the big one (rad/s).
  double max_abs_x = 0;
  for (double v : gyr_decoded[0]) max_abs_x = std::max(max_abs_x, std::abs(v));
  EXPECT_GT(max_abs_x, deg_to_rad(40.0));
}

TEST(PerceptionDecoder, StandingRobotReadsPlusGOnZ) {
  // sway_type0 row t = 1.98: settled, at rest.
  const auto lines = read_lines(simspark_dir() / "reference" / "dynamic" / "sway_type0_k10.perceptions.txt");
  PerceptionDecoder decoder;
  Perception p;
  bool found = false;
  for (const auto& line : lines) {
    ASSERT_TRUE(decoder.decode(line, p).ok());
    if (p.game.game_time_s == 1.98) {
      found = true;
      break;
    }
  }
  ASSERT_TRUE(found);
  EXPECT_EQ(p.accel_m_s2.z(), 9.81);
  EXPECT_LT(std::abs(p.accel_m_s2.x()), 0.02);
  EXPECT_LT(std::abs(p.accel_m_s2.y()), 0.02);
  // Both feet carry the robot's weight (4.6071 kg): the z forces add up to m g within rounding.
  const double fz = p.foot_contact(FootSensor::LeftFoot).force_n.z() + p.foot_contact(FootSensor::RightFoot).force_n.z();
  EXPECT_NEAR(fz, 4.6071 * kGravity_m_s2, 0.1);
}

// ---------------------------------------------------------------------------------------------
// Synthetic messages: each axis, each field, each error.

TEST(PerceptionDecoder, ConvertsEachAxisOfGyroAccAndFrp) {
  const Perception p = decode_ok(
      "(GYR (n torso) (rt 10.00 20.00 30.00))(ACC (n torso) (a 1.00 2.00 3.00))"
      "(FRP (n rf) (c 0.01 0.02 0.03) (f 4.00 5.00 6.00))(FRP (n lf1) (c -0.01 0.00 0.00) (f 0.00 0.00 7.00))");
  // SimSpark x right -> Strider -y; SimSpark y forward -> Strider x; z stays.
  EXPECT_EQ(p.gyro_rad_s, Eigen::Vector3d(deg_to_rad(20.0), -deg_to_rad(10.0), deg_to_rad(30.0)));
  EXPECT_EQ(p.accel_m_s2, Eigen::Vector3d(2.0, -1.0, 3.0));
  const FootContact& rf = p.foot_contact(FootSensor::RightFoot);
  ASSERT_TRUE(rf.contact);
  EXPECT_EQ(rf.foot_p_contact_m, Eigen::Vector3d(0.02, -0.01, 0.03));
  EXPECT_EQ(rf.force_n, Eigen::Vector3d(5.0, -4.0, 6.0));
  EXPECT_TRUE(p.foot_contact(FootSensor::LeftToe).contact);
  EXPECT_EQ(p.foot_contact(FootSensor::LeftToe).foot_p_contact_m.y(), 0.01);
  EXPECT_FALSE(p.foot_contact(FootSensor::LeftFoot).contact);
  EXPECT_FALSE(p.foot_contact(FootSensor::RightToe).contact);
}

TEST(PerceptionDecoder, EveryPlayModeAndTheTeamFields) {
  PerceptionDecoder decoder;
  Perception p;
  for (std::size_t i = 1; i < kPlayModeCount; ++i) {
    const std::string text = "(GS (sl 2) (sr 1) (t 12.50) (pm " + std::string(kPlayModeNames[i]) + "))";
    ASSERT_TRUE(decoder.decode(text, p).ok());
    EXPECT_EQ(p.game.play_mode, static_cast<PlayMode>(i));
    EXPECT_EQ(p.game.score_left, 2);
    EXPECT_EQ(p.game.score_right, 1);
    EXPECT_EQ(p.game.game_time_s, 12.5);
    EXPECT_FALSE(p.game.unum.has_value());
    EXPECT_EQ(p.counters.unknown_names, 0u);
  }
  ASSERT_TRUE(decoder.decode("(GS (unum 7) (team right) (sl 0) (sr 0) (t 0.00) (pm Kickoff))", p).ok());
  EXPECT_EQ(p.game.unum, 7);
  EXPECT_EQ(p.game.team_side, TeamSide::Right);
  EXPECT_EQ(p.game.play_mode, PlayMode::Unknown);
  EXPECT_EQ(p.counters.unknown_names, 1u);
  EXPECT_EQ(decoder.decode("(GS (team middle))", p).code, sexp::ErrorCode::Malformed);
  // "unknown" is the enum's name for Unknown, not a server play mode.
  EXPECT_EQ(play_mode_from_name("unknown"), PlayMode::Unknown);
  // The enum lists the server's play modes in the server's order, after Unknown: the server's
  // play-mode number is value - BeforeKickOff.
  EXPECT_EQ(static_cast<int>(PlayMode::PlayOn) - static_cast<int>(PlayMode::BeforeKickOff), 3);
  EXPECT_EQ(static_cast<int>(PlayMode::GameOver) - static_cast<int>(PlayMode::BeforeKickOff), 12);
  EXPECT_EQ(static_cast<int>(PlayMode::PassRight) - static_cast<int>(PlayMode::BeforeKickOff), 20);
}

TEST(PerceptionDecoder, HearBothFormats) {
  const Perception p = decode_ok("(hear Strider 12.30 self HELLO)(hear 7.00 -89.97 ball@3)");
  ASSERT_EQ(p.heard_count, 2u);
  EXPECT_EQ(p.heard[0].team.view(), "Strider");
  EXPECT_EQ(p.heard[0].game_time_s, 12.3);
  EXPECT_FALSE(p.heard[0].direction_rad.has_value());
  EXPECT_EQ(p.heard[0].message.view(), "HELLO");
  EXPECT_TRUE(p.heard[1].team.empty());
  ASSERT_TRUE(p.heard[1].direction_rad.has_value());
  EXPECT_EQ(*p.heard[1].direction_rad, deg_to_rad(-89.97));
  EXPECT_EQ(p.heard[1].message.view(), "ball@3");
}

TEST(PerceptionDecoder, GroundTruthWhenSent) {
  Perception p = decode_ok("(time (now 1.00))");
  EXPECT_FALSE(p.world_p_torso_m.has_value());
  EXPECT_FALSE(p.world_yaw_rad.has_value());
  p = decode_ok("(See (mypos -14.20 9.20 0.38) (myorien 90.00))");
  ASSERT_TRUE(p.world_p_torso_m.has_value());
  EXPECT_EQ(*p.world_p_torso_m, Eigen::Vector3d(-14.2, 9.2, 0.38));
  ASSERT_TRUE(p.world_yaw_rad.has_value());
  EXPECT_EQ(*p.world_yaw_rad, deg_to_rad(90.0));
  p = decode_ok("(mypos 1.00 2.00 3.00)");
  EXPECT_EQ(*p.world_p_torso_m, Eigen::Vector3d(1, 2, 3));
}

TEST(PerceptionDecoder, UnknownThingsAreSkippedAndCounted) {
  const Perception p = decode_ok(
      "(time (now 3.00))(XYZ (n foo) (q 1 2))(HJ (n zzj9) (ax 1.00))(HJ (n hj2) (ax 2.00))"
      "(FRP (n mf) (c 0 0 0) (f 0 0 1))(See (Q (pol 1 2 3)) (P (team A) (id 2) (tail (pol 1 1 1))))(GS (zz 1) (pm PlayOn))");
  EXPECT_EQ(p.sim_time_s, 3.0);
  EXPECT_EQ(p.counters.unknown_perceptors, 1u);
  EXPECT_EQ(p.counters.unknown_joints, 1u);
  EXPECT_EQ(p.counters.unknown_names, 4u);  // mf, Q, tail, zz
  EXPECT_EQ(p.joint_angle(JointId::HeadPitch), deg_to_rad(2.0));
  EXPECT_EQ(p.vision.player_count, 1u);
  EXPECT_EQ(p.game.play_mode, PlayMode::PlayOn);
}

// rcssserver3d now and then prints a number that is not finite in a See (a failed decode seen
// in the omni scenario on rcssserver3d-sync): that object is skipped and counted, the rest of
// the perception stands.
TEST(PerceptionDecoder, ASeenObjectWithANumberThatIsNotFiniteIsSkippedAndCounted) {
  const Perception p = decode_ok(
      "(time (now 2.00))(See (L (pol nan 3.00 -1.00) (pol 1.00 2.00 3.00)) (F1L (pol -nan 1 1)) "
      "(P (team A) (id 2) (head (pol 1 inf 1))) (B (pol 1.00 2.00 3.00)) (L (pol 1 2 3) (pol 4 5 6)))"
      "(HJ (n hj2) (ax 2.00))");
  EXPECT_EQ(p.counters.bad_seen_numbers, 3u);
  EXPECT_EQ(p.vision.line_count, 1u);
  EXPECT_FALSE(p.vision.landmark_seen[0]);
  EXPECT_EQ(p.vision.player_count, 0u);
  EXPECT_TRUE(p.vision.ball_seen);
  EXPECT_EQ(p.joint_angle(JointId::HeadPitch), deg_to_rad(2.0));
  // Outside a See a bad number still fails the perception.
  PerceptionDecoder decoder;
  Perception q;
  EXPECT_EQ(decoder.decode("(HJ (n hj1) (ax nan))", q).code, sexp::ErrorCode::BadNumber);
}

TEST(PerceptionDecoder, MalformedFieldsAreErrorsWithOffsets) {
  PerceptionDecoder decoder;
  Perception p;
  struct Case {
    std::string text;
    sexp::ErrorCode code;
    std::size_t offset;
  };
  const std::vector<Case> cases = {
      {"(HJ (n hj1) (ax abc))", sexp::ErrorCode::BadNumber, 16},
      {"(HJ (n hj1))", sexp::ErrorCode::Malformed, 0},
      {"(time (now 1.0))(GYR (n torso) (rt 1 2))", sexp::ErrorCode::Malformed, 31},
      {"(ACC (n torso) (a 1 2 3x))", sexp::ErrorCode::BadNumber, 22},
      {"(See (L (pol 1 2 3)))", sexp::ErrorCode::Malformed, 5},
      {"(See (B (pol 1 2 3) (pol 1 2 3)))", sexp::ErrorCode::Malformed, 5},
      {"(See (F1L (bad 1 2 3)))", sexp::ErrorCode::Malformed, 10},
      {"(hear 1.00 self)", sexp::ErrorCode::Malformed, 0},
      {"(time (now 1.0)) stray", sexp::ErrorCode::Malformed, 17},
      {"(time (now 1.0)", sexp::ErrorCode::Truncated, 15},
      {"", sexp::ErrorCode::Empty, 0},
  };
  for (const auto& c : cases) {
    const auto err = decoder.decode(c.text, p);
    EXPECT_EQ(err.code, c.code) << c.text;
    EXPECT_EQ(err.offset, c.offset) << c.text;
    EXPECT_FALSE(err.message.empty());
  }
}

TEST(PerceptionDecoder, VisionCapacityOverflowIsCounted) {
  std::string text = "(See";
  for (std::size_t i = 0; i < kMaxSeenLines + 8; ++i) text += " (L (pol 1.00 2.00 3.00) (pol 4.00 5.00 6.00))";
  for (std::size_t i = 0; i < kMaxSeenPlayers + 2; ++i) text += " (P (team T) (id " + std::to_string(i) + "))";
  text += ")";
  const Perception p = decode_ok(text);
  EXPECT_EQ(p.vision.line_count, kMaxSeenLines);
  EXPECT_EQ(p.vision.player_count, kMaxSeenPlayers);
  EXPECT_EQ(p.vision.overflow_count, 10u);
  EXPECT_EQ(p.counters.dropped, 10u);
  EXPECT_EQ(p.vision.lines[kMaxSeenLines - 1].end.distance_m, 4.0);
}

TEST(PerceptionDecoder, ResetsBetweenMessages) {
  PerceptionDecoder decoder;
  Perception p;
  ASSERT_TRUE(decoder.decode("(HJ (n hj1) (ax 5.00))(FRP (n lf) (c 0 0 0) (f 0 0 1))(See (B (pol 1 2 3)))", p).ok());
  EXPECT_TRUE(p.joint_present[index(JointId::HeadYaw)]);
  ASSERT_TRUE(decoder.decode("(time (now 2.00))", p).ok());
  EXPECT_FALSE(p.joint_present[index(JointId::HeadYaw)]);
  EXPECT_FALSE(p.foot_contact(FootSensor::LeftFoot).contact);
  EXPECT_FALSE(p.vision.present);
  EXPECT_FALSE(p.vision.ball_seen);
  EXPECT_FALSE(p.has_gyro);
}

TEST(PerceptionDecoder, NoAllocationOnceWarm) {
  std::vector<std::string> lines;
  for (const auto& file : strider::testing::perception_files())
    for (auto& line : read_lines(file)) lines.push_back(std::move(line));
  PerceptionDecoder decoder;
  Perception p;
  for (const auto& line : lines) ASSERT_TRUE(decoder.decode(line, p).ok());
  const strider::testing::AllocationCounter counter;
  std::size_t decoded = 0;
  for (const auto& line : lines) decoded += decoder.decode(line, p).ok() ? 1 : 0;
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(decoded, lines.size());
}

}  // namespace
}  // namespace strider::protocol
