// The monitor protocol writer against the real server's captures
// (../shared/simspark/captures/monitor_*.txt) and a monitor client written for the real server.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "strider/sim/monitor.hpp"
#include "strider_test_paths.hpp"
#include "test_monitor_client.hpp"

namespace {

using strider::protocol::PlayMode;
using strider::protocol::TeamSide;
using strider::robot::BodyId;
using strider::sim::MonitorMessageKind;
using strider::sim::MonitorRobot;
using strider::sim::MonitorSnapshot;
using strider::sim::MonitorWriter;

std::vector<std::string> read_lines(const std::string& name) {
  std::ifstream in(strider::testing::simspark_dir() / "captures" / name);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

// Parentheses and atoms, in order.
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ') {
      ++i;
    } else if (c == '(' || c == ')') {
      out.emplace_back(1, c);
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && text[j] != ' ' && text[j] != '(' && text[j] != ')') ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

bool is_number(const std::string& t, double& v) {
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end != t.c_str() && *end == '\0';
}

// Same structure and names token for token; numbers equal to the printed precision.
void expect_same_message(const std::string& ours, const std::string& theirs) {
  const auto a = tokens(ours);
  const auto b = tokens(theirs);
  ASSERT_EQ(a.size(), b.size());
  int mismatches = 0;
  for (std::size_t i = 0; i < a.size() && mismatches < 5; ++i) {
    double x = 0.0;
    double y = 0.0;
    if (is_number(a[i], x) && is_number(b[i], y)) {
      if (std::fabs(x - y) > 1e-6 * std::max(1.0, std::fabs(y))) {
        ADD_FAILURE() << "token " << i << ": ours " << a[i] << ", server " << b[i];
        ++mismatches;
      }
    } else if (a[i] != b[i]) {
      ADD_FAILURE() << "token " << i << ": ours '" << a[i] << "', server '" << b[i] << "'";
      ++mismatches;
    }
  }
}

// The robot of a capture, as the client reads it, turned into the writer's input.
void fill_robot(const monitor_client::RobotView& view, int robot_type, int unum, TeamSide side, MonitorRobot& r) {
  r.robot_type = robot_type;
  r.unum = unum;
  r.side = side;
  const auto order = strider::sim::monitor_body_order(robot_type);
  ASSERT_EQ(order.size(), view.world_T_bodies.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    r.world_T_body[strider::robot::index(order[k])].matrix() = view.world_T_bodies[k].cast<double>();
}

Eigen::Isometry3d ball_from_client(const monitor_client::Scene& s) {
  for (const auto& n : s.roots)
    for (const auto& c : n.children)
      if (c.load == "models/soccerball.obj") {
        Eigen::Isometry3d t;
        t.matrix() = n.slt.value().cast<double>();
        return t;
      }
  ADD_FAILURE() << "no ball";
  return Eigen::Isometry3d::Identity();
}

MonitorSnapshot snapshot_from_client(const monitor_client::Scene& s) {
  MonitorSnapshot snap;
  snap.game.team_left.assign("Test");
  snap.world_T_ball = ball_from_client(s);
  const auto robots = monitor_client::find_robots(s);
  EXPECT_EQ(robots.size(), 1u);
  snap.robots.emplace_back();
  fill_robot(robots.at(0), 0, 1, TeamSide::Left, snap.robots.back());
  return snap;
}

TEST(MonitorWriter, FullStateMatchesTheServerCaptureTokenForToken) {
  const auto lines = read_lines("monitor_fullstate_and_updates_with_nao.txt");
  ASSERT_EQ(lines.size(), 3u);
  const auto scene = monitor_client::read_full_state(lines[0]);
  const MonitorSnapshot snap = snapshot_from_client(scene);

  MonitorWriter writer;
  std::string out;
  EXPECT_EQ(writer.write(snap, false, out), MonitorMessageKind::FullState);
  expect_same_message(out, lines[0]);
  EXPECT_EQ(static_cast<int>(writer.last_matrix_count()), monitor_client::count_slt(lines[0]));
}

TEST(MonitorWriter, UpdateOfAStillSceneMatchesTheServerCapture) {
  const auto lines = read_lines("monitor_fullstate_and_updates_with_nao.txt");
  const MonitorSnapshot snap = snapshot_from_client(monitor_client::read_full_state(lines[0]));
  MonitorWriter writer;
  std::string out;
  writer.write(snap, false, out);
  for (int k = 1; k <= 2; ++k) {
    EXPECT_EQ(writer.write(snap, false, out), MonitorMessageKind::Update);
    EXPECT_EQ(out, lines[static_cast<std::size_t>(k)]);
    EXPECT_EQ(writer.last_matrix_count(), 0u);
  }
}

TEST(MonitorWriter, UpdatesWithMotionMatchTheServerCapture) {
  // The client follows the server: the capture's full state, then its updates with motion. Fed the
  // poses the client knows after each update, the writer sends the same matrices as the server.
  const auto full = read_lines("monitor_fullstate_and_updates_with_nao.txt");
  const auto motion = read_lines("monitor_rds_with_motion.txt");
  ASSERT_EQ(motion.size(), 5u);
  auto scene = monitor_client::read_full_state(full[0]);
  EXPECT_EQ(monitor_client::apply_update(scene, motion[0]), 23);

  MonitorWriter writer;
  std::string out;
  writer.write(snapshot_from_client(scene), false, out);
  for (std::size_t k = 1; k < motion.size(); ++k) {
    const int sent = monitor_client::apply_update(scene, motion[k]);
    EXPECT_GT(sent, 0);
    EXPECT_EQ(writer.write(snapshot_from_client(scene), false, out), MonitorMessageKind::Update);
    expect_same_message(out, motion[k]);
    EXPECT_EQ(static_cast<int>(writer.last_matrix_count()), sent);
  }
}

TEST(MonitorWriter, ClientWrittenForTheServerReadsOursTheSameWay) {
  const auto lines = read_lines("monitor_fullstate_and_updates_with_nao.txt");
  const auto theirs = monitor_client::read_full_state(lines[0]);
  MonitorWriter writer;
  std::string out;
  writer.write(snapshot_from_client(theirs), false, out);
  const auto ours = monitor_client::read_full_state(out);

  const auto a = monitor_client::find_robots(ours);
  const auto b = monitor_client::find_robots(theirs);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].mesh, "models/naobody0.obj");
  EXPECT_EQ(a[0].mesh, b[0].mesh);
  EXPECT_EQ(a[0].unum, b[0].unum);
  EXPECT_EQ(a[0].team, b[0].team);
  EXPECT_TRUE(a[0].world_T_torso.isApprox(b[0].world_T_torso, 1e-6f));
  EXPECT_EQ(ours.header.at("play_mode"), theirs.header.at("play_mode"));
  EXPECT_EQ(ours.header.at("team_left"), theirs.header.at("team_left"));
  EXPECT_EQ(ours.header.at("FieldLength"), theirs.header.at("FieldLength"));
  EXPECT_EQ(ours.header.at("play_modes"), theirs.header.at("play_modes"));
}

MonitorSnapshot one_robot(int robot_type, const Eigen::Isometry3d& world_T_torso) {
  MonitorSnapshot s;
  MonitorRobot r;
  r.robot_type = robot_type;
  r.unum = 7;
  r.side = TeamSide::Right;
  for (auto& t : r.world_T_body) t = world_T_torso;
  s.robots.push_back(r);
  return s;
}

TEST(MonitorWriter, UpdateOmitsMatricesWithinFiveMillimetresOfTheLastSent) {
  Eigen::Isometry3d pose = Eigen::Isometry3d(Eigen::Translation3d(-3.0, 2.0, 0.38));
  MonitorWriter writer;
  std::string out;
  writer.write(one_robot(0, pose), false, out);
  auto client = monitor_client::read_full_state(out);
  EXPECT_EQ(monitor_client::find_robots(client).at(0).unum, 7);
  EXPECT_EQ(monitor_client::find_robots(client).at(0).team, "matRight");

  // 4 mm: omitted. 8 mm from the last sent: written. 12 mm: 4 mm from the last sent: omitted.
  const double steps_m[] = {0.004, 0.008, 0.012, 0.0185};
  const bool sent[] = {false, true, false, true};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Isometry3d moved = Eigen::Translation3d(steps_m[k], 0.0, 0.0) * pose;
    writer.write(one_robot(0, moved), false, out);
    const int count = monitor_client::count_slt(out);
    monitor_client::apply_update(client, out);
    const auto torso = monitor_client::find_robots(client).at(0).world_T_torso;
    // Every body moved alike: all 23 matrices or none.
    EXPECT_EQ(count, sent[k] ? 23 : 0) << "step " << k;
    if (sent[k]) {
      EXPECT_NEAR(torso(0, 3), -3.0 + steps_m[k], 1e-5);
    }
  }
  // (reqfullstate): exact values of everything.
  const Eigen::Isometry3d last = Eigen::Translation3d(0.0185, 0.0, 0.0) * pose;
  EXPECT_EQ(writer.write(one_robot(0, last), true, out), MonitorMessageKind::FullState);
  client = monitor_client::read_full_state(out);
  EXPECT_NEAR(monitor_client::find_robots(client).at(0).world_T_torso(0, 3), -3.0 + 0.0185, 1e-6);
}

TEST(MonitorWriter, RotationChangesAreComparedElementWise) {
  const Eigen::Isometry3d pose(Eigen::Translation3d(0.0, 0.0, 0.38));
  MonitorWriter writer;
  std::string out;
  writer.write(one_robot(0, pose), false, out);
  // A yaw of 0.004 rad moves the matrix elements by about 0.004: omitted; 0.006 rad: written.
  writer.write(one_robot(0, pose * Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitZ())), false, out);
  EXPECT_EQ(writer.last_matrix_count(), 0u);
  writer.write(one_robot(0, pose * Eigen::AngleAxisd(0.006, Eigen::Vector3d::UnitZ())), false, out);
  EXPECT_EQ(writer.last_matrix_count(), 23u);
}

TEST(MonitorWriter, GameStateItemsAreSentWhenTheyChange) {
  MonitorSnapshot s = one_robot(0, Eigen::Isometry3d::Identity());
  MonitorWriter writer;
  std::string out;
  writer.write(s, false, out);
  EXPECT_NE(out.find("(play_modes BeforeKickOff KickOff_Left KickOff_Right PlayOn"), std::string::npos);
  EXPECT_NE(out.find("(time 0)(half 1)(score_left 0)(score_right 0)(play_mode 0))(RSG 0 1)"), std::string::npos);

  writer.write(s, false, out);
  EXPECT_EQ(out.rfind("((time 0))(RDS 0 1)(", 0), 0u);

  s.game.game_time_s = 12.34;
  s.game.play_mode = PlayMode::PlayOn;
  s.game.team_left.assign("Strider");
  s.game.score_right = 2;
  writer.write(s, false, out);
  EXPECT_EQ(out.rfind("((time 12.34)(team_left Strider)(score_right 2)(play_mode 3))(RDS 0 1)(", 0), 0u) << out.substr(0, 80);
  writer.write(s, false, out);
  EXPECT_EQ(out.rfind("((time 12.34))(RDS", 0), 0u);
  s.game.play_mode = PlayMode::GameOver;
  writer.write(s, false, out);
  EXPECT_EQ(out.rfind("((time 12.34)(play_mode 12))(RDS", 0), 0u);
  // A full state repeats everything.
  writer.write(s, true, out);
  EXPECT_NE(out.find("(time 12.34)(team_left Strider)(half 1)(score_left 0)(score_right 2)(play_mode 12))(RSG"),
            std::string::npos);
}

TEST(MonitorWriter, ChangedSceneGraphIsResentInFull) {
  MonitorSnapshot s = one_robot(0, Eigen::Isometry3d::Identity());
  MonitorWriter writer;
  std::string out;
  writer.write(s, false, out);
  EXPECT_EQ(writer.write(s, false, out), MonitorMessageKind::Update);
  s.robots.push_back(s.robots[0]);
  s.robots[1].unum = 8;
  EXPECT_EQ(writer.write(s, false, out), MonitorMessageKind::FullState);
  EXPECT_EQ(monitor_client::find_robots(monitor_client::read_full_state(out)).size(), 2u);
  EXPECT_EQ(writer.write(s, false, out), MonitorMessageKind::Update);
  s.robots[1].side.reset();  // e.g. a robot not yet initialised: no team or number materials
  EXPECT_EQ(writer.write(s, false, out), MonitorMessageKind::FullState);
  const auto robots = monitor_client::find_robots(monitor_client::read_full_state(out));
  EXPECT_EQ(robots.at(1).unum, std::nullopt);
  EXPECT_EQ(robots.at(1).team, "");
  s.robots.erase(s.robots.begin());
  EXPECT_EQ(writer.write(s, false, out), MonitorMessageKind::FullState);
}

TEST(MonitorWriter, EveryRobotTypeHasItsMeshesAndType4ItsToes) {
  for (int type = 0; type < strider::sim::kRobotTypeCount; ++type) {
    MonitorWriter writer;
    std::string out;
    writer.write(one_robot(type, Eigen::Isometry3d::Identity()), false, out);
    const auto robots = monitor_client::find_robots(monitor_client::read_full_state(out));
    ASSERT_EQ(robots.size(), 1u);
    EXPECT_EQ(robots[0].mesh, "models/naobody" + std::to_string(type) + ".obj");
    EXPECT_EQ(robots[0].world_T_bodies.size(), type == 4 ? 25u : 23u);
    EXPECT_NE(out.find("models/rshank" + std::to_string(type) + ".obj"), std::string::npos);
    EXPECT_NE(out.find("matType" + std::to_string(type)), std::string::npos);
    // Type 4: foot mesh scaled to the foot box (0.16 - toe) and to the toe box.
    EXPECT_EQ(out.find("(sSc 0.08 0.0622412 0.08)") != std::string::npos, type == 4);
    EXPECT_EQ(out.find("(sSc 0.08 0.0228258 0.04)") != std::string::npos, type == 4);
  }
}

TEST(MonitorWriter, LocalRotationIsRxRyRzInDegrees) {
  // Against Eigen's angle-axis products in double precision.
  for (const auto& angles : std::vector<Eigen::Vector3f>{{90, 180, 0}, {-90, 0, 180}, {90, 90, 0}, {10, -20, 30}}) {
    const Eigen::Matrix3d expected =
        (Eigen::AngleAxisd(angles.x() * M_PI / 180, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(angles.y() * M_PI / 180, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(angles.z() * M_PI / 180, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const Eigen::Matrix4f m = strider::sim::simspark_local_rotation(angles.x(), angles.y(), angles.z());
    const Eigen::Matrix3d got = m.topLeftCorner<3, 3>().cast<double>();
    EXPECT_TRUE(got.isApprox(expected, 1e-6));
    EXPECT_EQ(m.col(3), Eigen::Vector4f(0, 0, 0, 1));
  }
}

}  // namespace
