// The parameter schema: defaults, the write/read round trip, unit conversion, and one test per
// class of error, each asserting that the message names the file, the key path, the value and
// what is allowed.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "strider/common/params.hpp"
#include "strider/common/units.hpp"

namespace demo {

namespace params = strider::params;
using strider::JointArray;
using strider::JointId;

enum class Mode { Sync, Realtime };

struct ZmpParams {
  double double_support_s = 0;
};

struct WalkParams {
  double step_duration_s = 0;
  double max_turn_rad = 0;
  int max_steps = 0;
  bool enabled = false;
  std::string name;
  Mode mode = Mode::Sync;
  std::array<double, 3> offset_m{};
  JointArray<double> posture_rad{};
  ZmpParams zmp;
};

void declare_block(params::Block& b, ZmpParams& p) {
  b.real("double_support_s", p.double_support_s,
         {.unit = params::kSeconds, .def = 0.1, .min = 0.0, .max = 0.5, .doc = "Double support time."});
}

JointArray<double> posture_defaults_deg() {
  JointArray<double> d{};
  d[strider::index(JointId::LKnee)] = -60.0;
  d[strider::index(JointId::RKnee)] = -60.0;
  d[strider::index(JointId::LHipPitch)] = 30.5;
  return d;
}

void declare_params(params::Block& root, WalkParams& p) {
  params::Block walk = root.block("walk", "Walking engine.");
  walk.real("step_duration_s", p.step_duration_s,
            {.unit = params::kSeconds, .def = 0.3, .min = 0.05, .max = 1.0, .doc = "Duration of one step."});
  walk.real("max_turn_deg", p.max_turn_rad,
            {.unit = params::kDegrees, .def = 20.0, .min = 0.0, .max = 45.0, .doc = "Largest turn per step."});
  walk.integer("max_steps", p.max_steps, {.def = 10, .min = 1, .max = 100, .doc = "Steps before stopping."});
  walk.boolean("enabled", p.enabled, {.def = true, .doc = "Walk at all."});
  walk.text("name", p.name, {.def = "default \"walk\"", .doc = "A label."});
  walk.choice("mode", p.mode, {{"sync", Mode::Sync}, {"realtime", Mode::Realtime}}, Mode::Realtime, "Server mode.");
  walk.reals("offset_m", p.offset_m,
             {.unit = params::kMeters, .def = {0.01, -0.02, 0.0}, .min = -0.1, .max = 0.1, .doc = "Torso offset."});
  walk.joints("posture_deg", p.posture_rad,
              {.unit = params::kDegrees, .def = posture_defaults_deg(), .min = -130.0, .max = 130.0,
               .doc = "Standing posture."});
  walk.block("zmp", p.zmp, "ZMP planner.");
}

}  // namespace demo

namespace {

namespace params = strider::params;
using demo::WalkParams;
using strider::deg_to_rad;
using strider::index;
using strider::JointId;

constexpr const char* kFile = "params/walk.yaml";

// The default file with one line replaced (the line must exist exactly once).
std::string defaults_with(const std::string& from, const std::string& to) {
  std::string text = params::default_yaml<WalkParams>();
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  EXPECT_EQ(text.find(from, pos + 1), std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// The message of the params::Error that loading `yaml` throws ("" if none).
std::string error_of(const std::string& yaml) {
  try {
    (void)params::load_string<WalkParams>(yaml, kFile);
  } catch (const params::Error& e) {
    return e.what();
  }
  return "";
}

void expect_equal(const WalkParams& a, const WalkParams& b) {
  EXPECT_EQ(a.step_duration_s, b.step_duration_s);
  EXPECT_EQ(a.max_turn_rad, b.max_turn_rad);
  EXPECT_EQ(a.max_steps, b.max_steps);
  EXPECT_EQ(a.enabled, b.enabled);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.offset_m, b.offset_m);
  EXPECT_EQ(a.posture_rad, b.posture_rad);
  EXPECT_EQ(a.zmp.double_support_s, b.zmp.double_support_s);
}

TEST(Params, DefaultsAreStoredInSiUnits) {
  const WalkParams p = params::defaults<WalkParams>();
  EXPECT_EQ(p.step_duration_s, 0.3);
  EXPECT_DOUBLE_EQ(p.max_turn_rad, 20.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(p.max_steps, 10);
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(p.name, "default \"walk\"");
  EXPECT_EQ(p.mode, demo::Mode::Realtime);
  EXPECT_EQ(p.offset_m, (std::array<double, 3>{0.01, -0.02, 0.0}));
  EXPECT_DOUBLE_EQ(p.posture_rad[index(JointId::LKnee)], -60.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(p.posture_rad[index(JointId::LHipPitch)], 30.5 * std::numbers::pi / 180.0);
  EXPECT_EQ(p.posture_rad[index(JointId::HeadYaw)], 0.0);
  EXPECT_EQ(p.zmp.double_support_s, 0.1);
}

TEST(Params, DefaultFileReadsBackToTheDefaults) {
  const std::string text = params::default_yaml<WalkParams>();
  expect_equal(params::load_string<WalkParams>(text, kFile), params::defaults<WalkParams>());
}

TEST(Params, DefaultFileRoundTripsThroughDisk) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("strider_params_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".yaml");
  params::write_defaults<WalkParams>(file);
  const WalkParams p = params::load<WalkParams>(file);
  std::filesystem::remove(file);
  expect_equal(p, params::defaults<WalkParams>());
}

TEST(Params, ValuesAreReadAndDegreesConvertedOnce) {
  std::string text = defaults_with("step_duration_s: 0.3", "step_duration_s: 0.25");
  text.replace(text.find("max_turn_deg: 20.0"), 18, "max_turn_deg: 45");
  text.replace(text.find("mode: realtime"), 14, "mode: sync");
  text.replace(text.find("LKnee: -60.0"), 12, "LKnee: -90");
  text.replace(text.find("offset_m: [0.01, -0.02, 0.0]"), 28, "offset_m: [0.1, 0, -0.1]");
  const WalkParams p = params::load_string<WalkParams>(text, kFile);
  EXPECT_EQ(p.step_duration_s, 0.25);
  EXPECT_DOUBLE_EQ(p.max_turn_rad, std::numbers::pi / 4.0);
  EXPECT_EQ(p.mode, demo::Mode::Sync);
  EXPECT_DOUBLE_EQ(p.posture_rad[index(JointId::LKnee)], -std::numbers::pi / 2.0);
  EXPECT_DOUBLE_EQ(p.posture_rad[index(JointId::RKnee)], deg_to_rad(-60.0));
  EXPECT_EQ(p.offset_m, (std::array<double, 3>{0.1, 0.0, -0.1}));
}

TEST(Params, OutOfRangeNamesFileKeyValueAndRange) {
  EXPECT_EQ(error_of(defaults_with("step_duration_s: 0.3", "step_duration_s: 3.5")),
            "params/walk.yaml: walk.step_duration_s = 3.5 is outside [0.05, 1.0] s");
  EXPECT_EQ(error_of(defaults_with("double_support_s: 0.1", "double_support_s: -0.01")),
            "params/walk.yaml: walk.zmp.double_support_s = -0.01 is outside [0.0, 0.5] s");
  // Degrees: the message speaks the file's unit.
  EXPECT_EQ(error_of(defaults_with("max_turn_deg: 20.0", "max_turn_deg: 90")),
            "params/walk.yaml: walk.max_turn_deg = 90 is outside [0.0, 45.0] deg");
  EXPECT_EQ(error_of(defaults_with("max_steps: 10", "max_steps: 101")),
            "params/walk.yaml: walk.max_steps = 101 is outside [1, 100]");
  EXPECT_EQ(error_of(defaults_with("LKnee: -60.0", "LKnee: 131")),
            "params/walk.yaml: walk.posture_deg.LKnee = 131 is outside [-130.0, 130.0] deg");
  EXPECT_EQ(error_of(defaults_with("offset_m: [0.01, -0.02, 0.0]", "offset_m: [0.01, -0.2, 0.0]")),
            "params/walk.yaml: walk.offset_m[1] = -0.2 is outside [-0.1, 0.1] m");
  EXPECT_EQ(error_of(defaults_with("step_duration_s: 0.3", "step_duration_s: .nan")),
            "params/walk.yaml: walk.step_duration_s = .nan is outside [0.05, 1.0] s");
}

TEST(Params, MissingKeyNamesKeyAndRange) {
  EXPECT_EQ(error_of(defaults_with("    double_support_s: 0.1\n", "")),
            "params/walk.yaml: missing key walk.zmp.double_support_s (real in [0.0, 0.5] s, default 0.1: "
            "Double support time.)");
  EXPECT_EQ(error_of(defaults_with("    RToe: 0.0\n", "")),
            "params/walk.yaml: missing key walk.posture_deg.RToe (real in [-130.0, 130.0] deg, default 0.0)");
  const std::string empty = error_of("");
  EXPECT_EQ(empty.rfind("params/walk.yaml: missing key walk (block of keys: step_duration_s, ", 0), 0u) << empty;
}

TEST(Params, UnknownKeyNamesKeyAndAllowedKeys) {
  EXPECT_EQ(error_of(defaults_with("    double_support_s: 0.1\n", "    double_support_s: 0.1\n    foo: 1\n")),
            "params/walk.yaml: unknown key walk.zmp.foo (allowed in walk.zmp: double_support_s)");
  const std::string top = error_of(params::default_yaml<WalkParams>() + "run: 1\n");
  EXPECT_EQ(top, "params/walk.yaml: unknown key run (allowed at the top level: walk)");
  const std::string joint = error_of(defaults_with("RToe: 0.0", "RToe: 0.0\n    LFinger: 3"));
  EXPECT_EQ(joint.rfind("params/walk.yaml: unknown key walk.posture_deg.LFinger (allowed in walk.posture_deg: "
                        "HeadYaw, HeadPitch, ",
                        0),
            0u)
      << joint;
}

TEST(Params, DuplicateKeyIsAnError) {
  EXPECT_EQ(error_of(defaults_with("step_duration_s: 0.3", "step_duration_s: 0.3\n  step_duration_s: 0.4")),
            "params/walk.yaml: duplicate key walk.step_duration_s");
}

TEST(Params, WrongTypeNamesKeyValueAndExpectation) {
  EXPECT_EQ(error_of(defaults_with("step_duration_s: 0.3", "step_duration_s: abc")),
            "params/walk.yaml: walk.step_duration_s = abc is not a number (expected a real in [0.05, 1.0] s, "
            "default 0.3)");
  EXPECT_EQ(error_of(defaults_with("step_duration_s: 0.3", "step_duration_s: [1, 2]")),
            "params/walk.yaml: walk.step_duration_s = [1, 2] is not a number (expected a real in [0.05, 1.0] s, "
            "default 0.3)");
  EXPECT_EQ(error_of(defaults_with("max_steps: 10", "max_steps: 2.5")),
            "params/walk.yaml: walk.max_steps = 2.5 is not an integer (expected an integer in [1, 100])");
  EXPECT_EQ(error_of(defaults_with("enabled: true", "enabled: maybe")),
            "params/walk.yaml: walk.enabled = maybe is not a boolean (expected true or false)");
  EXPECT_EQ(error_of(defaults_with("mode: realtime", "mode: fast")),
            "params/walk.yaml: walk.mode = fast is not one of {sync, realtime}");
  EXPECT_EQ(error_of(defaults_with("name: \"default \\\"walk\\\"\"", "name: {a: 1}")),
            "params/walk.yaml: walk.name = {a: 1} is not a string");
  EXPECT_EQ(error_of(defaults_with("offset_m: [0.01, -0.02, 0.0]", "offset_m: [0.01, 0.02]")),
            "params/walk.yaml: walk.offset_m = [0.01, 0.02] has 2 entries, expected 3 (each in [-0.1, 0.1] m)");
  EXPECT_EQ(error_of(defaults_with("offset_m: [0.01, -0.02, 0.0]", "offset_m: 0.01")),
            "params/walk.yaml: walk.offset_m = 0.01 is not a list (expected 3 reals, each in [-0.1, 0.1] m)");
  const std::string block = error_of("walk: 3\n");
  EXPECT_EQ(block.rfind("params/walk.yaml: walk = 3 is not a block of keys (expected keys: step_duration_s, ", 0), 0u)
      << block;
}

TEST(Params, SyntaxErrorAndUnreadableFileNameTheFile) {
  const std::string syntax = error_of("walk: [1, 2\n");
  EXPECT_EQ(syntax.rfind("params/walk.yaml: line ", 0), 0u) << syntax;
  EXPECT_NE(syntax.find("YAML syntax error"), std::string::npos) << syntax;
  try {
    (void)params::load<WalkParams>("/nonexistent/strider/walk.yaml");
    FAIL() << "no error";
  } catch (const params::Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/strider/walk.yaml: cannot open the file for reading");
  }
}

namespace bad {
struct P {
  double x = 0;
};
struct NoSuffix : P {};
struct DefaultOutside : P {};
struct Twice : P {};
void declare_params(params::Block& root, NoSuffix& p) {
  root.real("duration", p.x, {.unit = params::kSeconds, .def = 0.1, .min = 0, .max = 1, .doc = "d"});
}
void declare_params(params::Block& root, DefaultOutside& p) {
  root.real("duration_s", p.x, {.unit = params::kSeconds, .def = 2, .min = 0, .max = 1, .doc = "d"});
}
void declare_params(params::Block& root, Twice& p) {
  root.real("a_s", p.x, {.unit = params::kSeconds, .def = 0.1, .min = 0, .max = 1, .doc = "d"});
  root.real("a_s", p.x, {.unit = params::kSeconds, .def = 0.1, .min = 0, .max = 1, .doc = "d"});
}
}  // namespace bad

TEST(Params, MistakesInDeclarationsAreCaught) {
  EXPECT_THROW((void)params::defaults<bad::NoSuffix>(), std::logic_error);
  EXPECT_THROW((void)params::defaults<bad::DefaultOutside>(), std::logic_error);
  EXPECT_THROW((void)params::defaults<bad::Twice>(), std::logic_error);
}

TEST(Params, DescribeListsEveryKeyWithUnitRangeAndMeaning) {
  const std::string doc = params::describe<WalkParams>();
  EXPECT_NE(doc.find("walk.step_duration_s  (real in [0.05, 1.0] s, default 0.3)\n    Duration of one step."),
            std::string::npos)
      << doc;
  EXPECT_NE(doc.find("walk.zmp.double_support_s  (real in [0.0, 0.5] s, default 0.1)"), std::string::npos);
  EXPECT_NE(doc.find("walk.mode  (one of {sync, realtime}, default realtime)"), std::string::npos);
  EXPECT_NE(doc.find("walk.posture_deg  (one real per joint label, each in [-130.0, 130.0] deg)"), std::string::npos);
  EXPECT_NE(doc.find("LKnee -60.0"), std::string::npos);
}

}  // namespace
