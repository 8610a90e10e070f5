// The simulator's perceptions against the real server's messages: the same structure, names,
// order, units and two-decimal numbers as ../shared/simspark/captures/ for every robot type, and,
// along a replayed recording, the same values as the server sent (decoded with the project's
// decoder), vision included (within the server's noise).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <string>

#include "replay_runner.hpp"
#include "strider/protocol/perception_decoder.hpp"

namespace strider::sim::testing {
namespace {

// The message with every decimal number replaced by '#' and the See perceptor by "<See>".
std::string skeleton(std::string text) {
  const auto see = text.find("(See ");
  if (see != std::string::npos) {
    int depth = 0;
    std::size_t end = see;
    for (; end < text.size(); ++end) {
      if (text[end] == '(') ++depth;
      if (text[end] == ')' && --depth == 0) break;
    }
    text.replace(see, end + 1 - see, "<See>");
  }
  static const std::regex number(R"(-?[0-9]+\.[0-9]+)");
  return std::regex_replace(text, number, "#");
}

bool numbers_have_two_decimals(const std::string& text) {
  static const std::regex decimal(R"(-?[0-9]+\.([0-9]+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), decimal); it != std::sregex_iterator(); ++it)
    if ((*it)[1].length() != 2) return false;
  return true;
}

std::string capture_line_without_see(const std::string& file) {
  for (const auto& line : read_lines(strider::testing::simspark_dir() / "captures" / file))
    if (line.find("(See") == std::string::npos && line.find("(unum") == std::string::npos &&
        line.find("(FRP (n lf)") != std::string::npos)
      return line;
  return {};
}

TEST(PerceptionWire, SameStructureAsTheServerForEveryRobotType) {
  const std::array<const char*, 5> files{"perception_50_nao_rsg_noarg.txt", "perception_50_type1.txt",
                                         "perception_50_type2.txt", "perception_50_type3.txt",
                                         "perception_50_type4_toes.txt"};
  for (int type = 0; type < 5; ++type) {
    const std::string want = capture_line_without_see(files[static_cast<std::size_t>(type)]);
    ASSERT_FALSE(want.empty());
    WorldOptions o;
    o.vision = false;
    World w(o);
    const RobotIndex r = w.add_robot(nao(type));
    w.reset_zero_pose(r, Eigen::Vector3d(0.0, -1.0, 0.40), 0.0);
    for (int c = 0; c < 20; ++c) w.step();
    const std::string got(w.perception_text(r));
    EXPECT_EQ(skeleton(got), skeleton(want)) << "type " << type;
    EXPECT_TRUE(numbers_have_two_decimals(got)) << got;
  }
}

TEST(PerceptionWire, SeeHasTheServersStructure) {
  WorldOptions o;
  World w(o);
  const RobotIndex r = w.add_robot(nao(0));
  w.init_robot(r, protocol::TeamSide::Left, "Test", 1);
  w.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  for (int c = 0; c < 3; ++c) w.step();
  ASSERT_TRUE(w.perception(r).vision.present);
  const std::string got(w.perception_text(r));
  EXPECT_TRUE(numbers_have_two_decimals(got));
  // The See sits after HJ hj2 and before HJ raj1, as in the captures.
  const auto see = got.find("(See ");
  ASSERT_NE(see, std::string::npos);
  EXPECT_LT(got.find("(HJ (n hj2)"), see);
  EXPECT_GT(got.find("(HJ (n raj1)"), see);
  EXPECT_NE(got.find("(P (team Test) (id 1) (rlowerarm (pol "), std::string::npos) << got;
  EXPECT_NE(got.find("(G1R (pol "), std::string::npos);
  EXPECT_NE(got.find("(B (pol "), std::string::npos);
  EXPECT_NE(got.find("(L (pol "), std::string::npos);
}

// Along the replay: every message decodes to the server's values (the replay follows the server
// to a few hundredths of a millimetre, so the sensors agree to about their last printed digit).
void compare_with_server(const char* name, int type) {
  const Recording rec = load_recording(name, type);
  const auto lines = read_lines(strider::testing::simspark_dir() / "reference" / "dynamic" / (std::string(name) + ".perceptions.txt"));
  ASSERT_EQ(lines.size(), rec.rows.size());
  WorldOptions options;
  options.beam_noise = false;
  World world(options);
  const RobotIndex r = world.add_robot(nao(type));
  world.init_robot(r, protocol::TeamSide::Left, "Test", 1);
  world.step();
  world.set_play_mode(protocol::PlayMode::PlayOn);
  world.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  world.set_game_time(1.00);
  world.set_cycle(50);
  world.set_pending_command_text(r, rec.commands.at(0));
  protocol::PerceptionDecoder decoder;
  protocol::Perception server;
  protocol::Perception ours;
  int see_rows = 0;
  double worst_see_angle_deg = 0.0;
  // The first 5 s of the recording (the step-gait's foot lift and every contact pattern are in
  // them; the pose replay covers the rest).
  for (std::size_t i = 1; i + 1 < rec.rows.size() && rec.rows[i + 1].t <= 6.0; ++i) {
    world.set_command_text(r, rec.commands[i]);
    world.step();
    const std::string& want = lines[i + 1];
    const std::string got(world.perception_text(r));
    ASSERT_EQ(skeleton(got), skeleton(want)) << "row t " << rec.rows[i + 1].t;
    ASSERT_TRUE(numbers_have_two_decimals(got));
    ASSERT_FALSE(decoder.decode(want, server));
    ASSERT_FALSE(decoder.decode(got, ours));
    EXPECT_NEAR(ours.game.game_time_s, server.game.game_time_s, 1e-9);
    EXPECT_EQ(ours.game.play_mode, server.game.play_mode);
    const double t = rec.rows[i + 1].t;
    if (t < 1.3) continue;  // the landing's contact forces are stiff; the pose comparison covers it
    EXPECT_LT((ours.gyro_rad_s - server.gyro_rad_s).norm(), deg_to_rad(1.0)) << t;
    EXPECT_LT((ours.accel_m_s2 - server.accel_m_s2).norm(), 0.15) << t;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (!server.joint_present[j]) continue;
      EXPECT_NEAR(ours.joint_angle_rad[j], server.joint_angle_rad[j], deg_to_rad(0.011)) << t;
    }
    for (std::size_t k = 0; k < protocol::kFootSensorCount; ++k) {
      ASSERT_EQ(ours.foot[k].contact, server.foot[k].contact) << t;
      if (!server.foot[k].contact) continue;
      EXPECT_LT((ours.foot[k].force_n - server.foot[k].force_n).norm(), 0.5) << t;
      EXPECT_LT((ours.foot[k].foot_p_contact_m - server.foot[k].foot_p_contact_m).norm(), 0.0125) << t;
    }
    ASSERT_EQ(ours.vision.present, server.vision.present) << t;
    if (!server.vision.present) continue;
    ++see_rows;
    const auto& a = ours.vision;
    const auto& b = server.vision;
    for (std::size_t l = 0; l < protocol::kLandmarkCount; ++l) {
      ASSERT_EQ(a.landmark_seen[l], b.landmark_seen[l]) << protocol::kLandmarkNames[l] << " t " << t;
      if (!b.landmark_seen[l]) continue;
      EXPECT_NEAR(a.landmark[l].distance_m, b.landmark[l].distance_m, 0.01 * b.landmark[l].distance_m + 0.02);
      const double dh = rad_to_deg(std::abs(a.landmark[l].horizontal_rad - b.landmark[l].horizontal_rad));
      const double dv = rad_to_deg(std::abs(a.landmark[l].vertical_rad - b.landmark[l].vertical_rad));
      worst_see_angle_deg = std::max({worst_see_angle_deg, dh, dv});
      EXPECT_LT(dh, 1.0);
      EXPECT_LT(dv, 1.0);
    }
    ASSERT_EQ(a.ball_seen, b.ball_seen);
    if (b.ball_seen) {
      EXPECT_NEAR(a.ball.distance_m, b.ball.distance_m, 0.01 * b.ball.distance_m + 0.02);
    }
    ASSERT_EQ(a.player_count, b.player_count);
    for (std::size_t p = 0; p < b.player_count; ++p)
      for (std::size_t k = 0; k < protocol::kBodyPartCount; ++k) EXPECT_EQ(a.players[p].part_seen[k], b.players[p].part_seen[k]);
    EXPECT_NEAR(static_cast<double>(a.line_count), static_cast<double>(b.line_count), 1.0) << t;
  }
  EXPECT_GE(see_rows, 79);  // every third row of t 1.02 .. 6.00
  std::printf("%s: vision rows %d, worst landmark angle difference %.2f deg\n", name, see_rows, worst_see_angle_deg);
}

TEST(PerceptionWire, ReplayedMessagesCarryTheServersValuesType0) { compare_with_server("step_gait_type0_k10", 0); }
TEST(PerceptionWire, ReplayedMessagesCarryTheServersValuesType4) { compare_with_server("squat_type4_k10", 4); }

}  // namespace
}  // namespace strider::sim::testing
