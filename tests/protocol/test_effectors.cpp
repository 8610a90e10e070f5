#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "capture_files.hpp"
#include "strider/common/units.hpp"
#include "strider/protocol/effector_reader.hpp"
#include "strider/protocol/effector_writer.hpp"

namespace strider::protocol {
namespace {

namespace fs = std::filesystem;
using strider::testing::read_lines;

std::string write(const EffectorCommand& cmd) {
  EffectorWriter writer;
  std::string_view out;
  const auto err = writer.write(cmd, out);
  EXPECT_TRUE(err.ok()) << err.message;
  return std::string(out);
}

TEST(EffectorWriter, ExactStrings) {
  EffectorCommand scene;
  scene.scene = SceneRequest{};
  scene.scene->rsg_path.assign("rsg/agent/nao/nao_hetero.rsg");
  scene.scene->robot_type = 2;
  EXPECT_EQ(write(scene), "(scene rsg/agent/nao/nao_hetero.rsg 2)");
  scene.scene->rsg_path.assign("rsg/agent/nao/nao.rsg");
  scene.scene->robot_type.reset();
  EXPECT_EQ(write(scene), "(scene rsg/agent/nao/nao.rsg)");

  EffectorCommand init;
  init.init = InitRequest{};
  init.init->unum = 3;
  init.init->team_name.assign("Strider");
  EXPECT_EQ(write(init), "(init (unum 3)(teamname Strider))");

  EffectorCommand beam;
  beam.beam = BeamRequest{-14.2, 9.2, 0.0};
  EXPECT_EQ(write(beam), "(beam -14.2 9.2 0)");
  beam.beam = BeamRequest{-1.0, -0.0, deg_to_rad(90.0)};  // rad at the interface, degrees on the wire
  EXPECT_EQ(write(beam), "(beam -1 0 90)");
  beam.beam = BeamRequest{-0.5, 3.25, deg_to_rad(-30.5)};
  EXPECT_EQ(write(beam), "(beam -0.5 3.25 -30.5)");

  EffectorCommand cmd;
  cmd.set_speed(JointId::LHipPitch, 0.008614);
  cmd.set_speed(JointId::HeadYaw, -0.000001);  // prints -0.00000: written 0.00000
  cmd.set_speed(JointId::RToe, -1.5);
  cmd.set_speed(JointId::RAnkleRoll, -0.0);
  cmd.say = SayText::make("ball@3,-2");
  cmd.syn = true;
  EXPECT_EQ(write(cmd), "(he1 0.00000)(lle3 0.00861)(rle6 0.00000)(rle7 -1.50000)(say ball@3,-2)(syn)");

  EffectorCommand syn_only;
  syn_only.syn = true;
  EXPECT_EQ(write(syn_only), "(syn)");
}

TEST(EffectorWriter, RejectsNamesThatAreNotAtoms) {
  EffectorCommand cmd;
  cmd.init = InitRequest{};
  cmd.init->team_name.assign("two words");
  EffectorWriter writer;
  std::string_view out;
  EXPECT_EQ(writer.write(cmd, out).code, sexp::ErrorCode::Malformed);
  EXPECT_TRUE(out.empty());
  cmd.init->team_name.assign("");
  EXPECT_EQ(writer.write(cmd, out).code, sexp::ErrorCode::Malformed);
}

TEST(SayText, ValidatesTheServersRule) {
  EXPECT_TRUE(SayText::make("HELLO").has_value());
  EXPECT_TRUE(SayText::make("12345678901234567890").has_value());
  EXPECT_FALSE(SayText::make("123456789012345678901").has_value()) << "21 chars";
  EXPECT_FALSE(SayText::make("").has_value());
  EXPECT_FALSE(SayText::make("a b").has_value());
  EXPECT_FALSE(SayText::make("a(b").has_value());
  EXPECT_FALSE(SayText::make("a)b").has_value());
  EXPECT_FALSE(SayText::make("tab\t").has_value());
  EXPECT_FALSE(SayText::make("\x7f").has_value());
  EXPECT_EQ(SayText::make("~!@#")->view(), "~!@#");
}

// The controller that made the dynamic recordings (reference/dynamic/README.md): every joint,
// speed = k * radians(target_deg - HJ_deg), HJ as printed in that row's perception; settle rows
// (t < 2) use k = 20, target 0 and he1 + 0.001 on the first row; program rows k = 10.
std::map<std::string, double> program_targets(const std::string& program, double tp) {
  std::map<std::string, double> t;
  if (program == "squat") {
    const double h = 25.0 * (1.0 - std::cos(2.0 * kPi * 0.5 * tp));
    t["llj3"] = t["rlj3"] = h;
    t["llj4"] = t["rlj4"] = -2.0 * h;
    t["llj5"] = t["rlj5"] = h;
  } else if (program == "sway") {
    const double s = 8.0 * std::sin(2.0 * kPi * 0.7 * tp);
    t["llj2"] = t["rlj2"] = s;
    t["llj6"] = t["rlj6"] = -s;
  } else if (program == "arms") {
    const double a = 90.0 * std::sin(2.0 * kPi * 1.0 * tp);
    t["laj1"] = a;
    t["raj1"] = -a;
  } else if (program == "step_gait") {
    const double r = std::min(tp / 0.5, 1.0);
    double s = 0.0;
    if (tp >= 0.5) s = std::sin(2.0 * kPi * 1.0 * (tp - 0.5));
    const double al = std::max(0.0, s), ar = std::max(0.0, -s);
    t["llj2"] = t["rlj2"] = 6.0 * s;
    t["llj3"] = 20.0 * r + 10.0 * al;
    t["llj4"] = -40.0 * r - 20.0 * al;
    t["llj5"] = 20.0 * r + 10.0 * al;
    t["rlj3"] = 20.0 * r + 10.0 * ar;
    t["rlj4"] = -40.0 * r - 20.0 * ar;
    t["rlj5"] = 20.0 * r + 10.0 * ar;
  }
  return t;
}

// HJ angles in degrees, as printed, straight from the message text.
std::map<std::string, double> hinge_degrees(const std::string& perception) {
  sexp::Document doc;
  EXPECT_TRUE(doc.parse(perception).ok());
  std::map<std::string, double> out;
  for (sexp::Node item : doc.root().children()) {
    if (item.head() != "HJ") continue;
    double deg = 0.0;
    EXPECT_TRUE(sexp::to_double(item.child(2).child(1), deg).ok());
    out[std::string(item.child(1).child(1).text())] = deg;
  }
  return out;
}

TEST(EffectorWriter, ReproducesTheRecordedCommandsFromTheSpeeds) {
  const fs::path dir = strider::testing::simspark_dir() / "reference" / "dynamic";
  std::size_t settle_rows = 0, program_rows = 0, program_mismatches = 0;
  for (const std::string name : {"arms_type0_k10", "squat_type0_k10", "squat_type4_k10", "step_gait_type0_k10",
                                 "sway_type0_k10", "sway_type2_k10"}) {
    SCOPED_TRACE(name);
    const std::string program = name.substr(0, name.find("_type"));
    const auto commands = read_lines(dir / (name + ".commands.txt"));
    const auto perceptions = read_lines(dir / (name + ".perceptions.txt"));
    ASSERT_EQ(commands.size(), perceptions.size());
    const bool toes = name.find("type4") != std::string::npos;
    for (std::size_t r = 0; r < commands.size(); ++r) {
      const auto tab = commands[r].find('\t');
      ASSERT_NE(tab, std::string::npos);
      const double t = std::stod(commands[r].substr(0, tab));
      const std::string recorded = commands[r].substr(tab + 1);
      const auto hj = hinge_degrees(perceptions[r]);
      const bool settle = t < 2.0 - 1e-9;
      const double k = settle ? 20.0 : 10.0;
      const auto targets = settle ? std::map<std::string, double>{} : program_targets(program, t - 2.00);
      EffectorCommand cmd;
      for (std::size_t j = 0; j < (toes ? kJointCount : kJointCountNoToes); ++j) {
        const std::string perceptor(kJointNames[j].perceptor);
        const double target = targets.contains(perceptor) ? targets.at(perceptor) : 0.0;
        double speed = k * deg_to_rad(target - hj.at(perceptor));
        if (r == 0 && joint_at(j) == JointId::HeadYaw) speed += 0.001;
        cmd.set_speed(joint_at(j), speed);
      }
      cmd.syn = true;
      const std::string written = write(cmd);
      if (settle) {
        ASSERT_EQ(written, recorded) << "t = " << t;
        ++settle_rows;
      } else {
        ++program_rows;
        if (written != recorded) ++program_mismatches;
        EXPECT_EQ(written, recorded) << "t = " << t;
      }
    }
  }
  EXPECT_EQ(settle_rows, 6u * 51u);
  EXPECT_EQ(program_rows, 6u * 503u);
  EXPECT_EQ(program_mismatches, 0u);
}

TEST(EffectorReader, RoundTripsEveryRecordedCommand) {
  const fs::path dir = strider::testing::simspark_dir() / "reference" / "dynamic";
  EffectorReader reader;
  EffectorCommand cmd;
  EffectorReadCounters counters;
  std::size_t lines = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.path().string().ends_with(".commands.txt")) continue;
    for (const auto& line : read_lines(e.path())) {
      const std::string msg = line.substr(line.find('\t') + 1);
      ASSERT_TRUE(reader.read(msg, cmd, counters).ok());
      EXPECT_EQ(counters.unknown_effectors, 0u);
      EXPECT_EQ(counters.malformed, 0u);
      EXPECT_TRUE(cmd.syn);
      ASSERT_EQ(write(cmd), msg);
      ++lines;
    }
  }
  EXPECT_EQ(lines, 6u * 554u);
}

TEST(EffectorReader, ReadsEveryEffectorAndRoundTripsTheWriter) {
  EffectorCommand cmd;
  cmd.scene = SceneRequest{};
  cmd.scene->rsg_path.assign("rsg/agent/nao/nao_hetero.rsg");
  cmd.scene->robot_type = 4;
  cmd.init = InitRequest{};
  cmd.init->unum = 11;
  cmd.init->team_name.assign("Strider");
  cmd.beam = BeamRequest{-3.5, 2.25, deg_to_rad(45.0)};
  for (std::size_t j = 0; j < kJointCount; ++j) cmd.set_speed(joint_at(j), 0.125 * static_cast<double>(j) - 1.0);
  cmd.say = SayText::make("go!");
  cmd.syn = true;
  const std::string text = write(cmd);
  EffectorReader reader;
  EffectorCommand back;
  EffectorReadCounters counters;
  ASSERT_TRUE(reader.read(text, back, counters).ok());
  EXPECT_EQ(counters.unknown_effectors + counters.malformed, 0u);
  ASSERT_TRUE(back.scene && back.init && back.beam && back.say);
  EXPECT_EQ(back.scene->rsg_path.view(), "rsg/agent/nao/nao_hetero.rsg");
  EXPECT_EQ(back.scene->robot_type, 4);
  EXPECT_EQ(back.init->unum, 11);
  EXPECT_EQ(back.init->team_name.view(), "Strider");
  EXPECT_EQ(back.beam->x_m, -3.5);
  EXPECT_EQ(back.beam->y_m, 2.25);
  EXPECT_NEAR(back.beam->rot_rad, deg_to_rad(45.0), 1e-15);
  EXPECT_EQ(back.say->view(), "go!");
  EXPECT_TRUE(back.syn);
  EXPECT_EQ(back.send_hinge, cmd.send_hinge);
  EXPECT_EQ(back.hinge_speed_rad_s, cmd.hinge_speed_rad_s);  // multiples of 1/8 print exactly
  EXPECT_EQ(write(back), text);

  // Other spellings the server accepts: a space between init's fields, scene without a type.
  ASSERT_TRUE(reader.read("(scene rsg/agent/nao/nao.rsg)(init (unum 0) (teamname B))", back, counters).ok());
  EXPECT_FALSE(back.scene->robot_type.has_value());
  EXPECT_EQ(back.init->unum, 0);
  EXPECT_FALSE(back.syn);
}

TEST(EffectorReader, GarbageIsCountedAndIgnored) {
  EffectorReader reader;
  EffectorCommand cmd;
  EffectorReadCounters counters;
  ASSERT_TRUE(reader.read("(foo 1)(he1 abc)(he2 1.5)(say has space)(beam 1 2) bare ((x) 1)(lle1 1 2)(init (unum x))", cmd,
                          counters)
                  .ok());
  EXPECT_EQ(counters.unknown_effectors, 3u);  // foo, bare, ((x) 1)
  EXPECT_EQ(counters.malformed, 5u);          // he1 abc, say, beam, lle1 1 2, init
  EXPECT_TRUE(cmd.send_hinge[index(JointId::HeadPitch)]);
  EXPECT_EQ(cmd.hinge_speed_rad_s[index(JointId::HeadPitch)], 1.5);
  EXPECT_FALSE(cmd.send_hinge[index(JointId::HeadYaw)]);
  EXPECT_FALSE(cmd.say || cmd.beam || cmd.init);

  // An unbalanced message is ignored whole.
  const auto err = reader.read("(he1 1.0)(he2 2.0", cmd, counters);
  EXPECT_EQ(err.code, sexp::ErrorCode::Truncated);
  EXPECT_FALSE(cmd.send_hinge[index(JointId::HeadYaw)]);
  EXPECT_FALSE(cmd.syn);
}

TEST(EffectorWriter, DoesNotAllocate) {
  EffectorCommand cmd;
  for (std::size_t j = 0; j < kJointCount; ++j) cmd.set_speed(joint_at(j), 0.1 * static_cast<double>(j));
  cmd.syn = true;
  EffectorWriter writer;
  EffectorReader reader;
  EffectorCommand back;
  EffectorReadCounters counters;
  std::string_view out;
  ASSERT_TRUE(writer.write(cmd, out).ok());
  ASSERT_TRUE(reader.read(out, back, counters).ok());  // warm
  const strider::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    cmd.hinge_speed_rad_s[0] = 0.01 * i;
    if (!writer.write(cmd, out).ok() || !reader.read(out, back, counters).ok()) break;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(back.hinge_speed_rad_s[0], 0.99);
}

}  // namespace
}  // namespace strider::protocol
