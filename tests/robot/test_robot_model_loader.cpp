// load_robot_model's checks at the boundary: every error names the file and the key path.
#include "strider/robot/robot_model.hpp"
#include "strider_test_paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace strider::robot {
namespace {

std::filesystem::path yaml_path() { return strider::testing::source_dir() / "config/robots/nao.yaml"; }

std::string yaml_text() {
  std::ifstream in(yaml_path());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Loads the project's YAML with one text replacement; returns the error message ("" if none).
std::string error_after(const std::string& from, const std::string& to, int type = 0) {
  std::string text = yaml_text();
  const auto at = text.find(from);
  if (at == std::string::npos) return "replacement target not found: " + from;
  text.replace(at, from.size(), to);
  const auto path = std::filesystem::temp_directory_path() / "strider_nao_mutated.yaml";
  std::ofstream(path) << text;
  try {
    load_robot_model(path, type);
  } catch (const RobotModelError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

TEST(RobotModelLoader, LoadsEveryType) {
  for (int t = 0; t <= 4; ++t) {
    const RobotModel m = load_robot_model(yaml_path(), t);
    EXPECT_EQ(m.body_count(), body_count_for_type(t));
    EXPECT_EQ(m.joint_count(), joint_count_for_type(t));
    for (std::size_t i = 0; i < m.body_count(); ++i) EXPECT_EQ(m.bodies[i].id, body_at(i));
    for (std::size_t i = 0; i < m.joint_count(); ++i) EXPECT_EQ(m.hinges[i].id, joint_at(i));
    for (const Hinge& h : m.hinges) EXPECT_NEAR(h.axis.norm(), 1.0, 1e-15);
    EXPECT_EQ(m.sensors.force.size(), t == 4 ? 4u : 2u);
    EXPECT_EQ(m.colliders.size(), t == 4 ? 15u : 13u);
  }
}

TEST(RobotModelLoader, ErrorsNameTheFileAndTheKey) {
  std::string e = error_after("    mass_kg: 0.275", "    mass_kg: heavy");
  EXPECT_NE(e.find("strider_nao_mutated.yaml: bodies.lthigh.mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("'heavy'"), std::string::npos) << e;

  e = error_after("    mass_kg: 0.275", "    mass_kg: 0.275\n    colour: blue");
  EXPECT_NE(e.find("bodies.lthigh.colour: unknown key"), std::string::npos) << e;

  e = error_after("    mass_kg: 0.275", "    mass_kg: -0.275");
  EXPECT_NE(e.find("bodies.lthigh.mass_kg: must be > 0"), std::string::npos) << e;

  e = error_after("{joint: llj4,", "{joint: llj9,");
  EXPECT_NE(e.find("bodies.lshank.hinge.joint: unknown joint"), std::string::npos) << e;

  e = error_after("{joint: llj4,", "{joint: llj5,");
  EXPECT_NE(e.find("bodies.lshank.hinge.joint: joint 'llj5' moves body 'lankle'"), std::string::npos) << e;

  e = error_after("limits_deg: [-130, 1]", "limits_deg: [1, -130]");
  EXPECT_NE(e.find("bodies.lshank.hinge.limits_deg: lower must be below upper"), std::string::npos) << e;

  e = error_after("offset_from_parent_m: [0.005, 0.0, -0.125]", "offset_from_parent_m: [0.005, -0.125]");
  EXPECT_NE(e.find("bodies.lshank.offset_from_parent_m: expected a list of 3 numbers"), std::string::npos) << e;

  e = error_after("[0.01, 0.0, thigh_rel_hip2_z_m]", "[0.01, 0.0, thigh_length_m]");
  EXPECT_NE(e.find("robot-type parameter name, got 'thigh_length_m'"), std::string::npos) << e;

  e = error_after("not_collide_with: [lThighCollider]", "not_collide_with: [lThighColider]");
  EXPECT_NE(e.find("bodies.lshank.collider.not_collide_with: no collider named 'lThighColider'"), std::string::npos) << e;

  e = error_after("self_collision_freeze: [rae1, rae2, rae3, rae4]}", "self_collision_freeze: [rae1, rae2, rae3, rax4]}");
  EXPECT_NE(e.find("self_collision_freeze[3]: unknown joint effector name 'rax4'"), std::string::npos) << e;

  e = error_after("  rhip1:\n    parent: body", "  rhip1:\n    parent: rthigh");
  EXPECT_NE(e.find("bodies.rhip1.parent: a parent must come before its child"), std::string::npos) << e;

  e = error_after("    shape: {capsule: {radius: 0.015, length: 0.08}}", "    shape: {cone: {radius: 0.015}}");
  EXPECT_NE(e.find("bodies.neck.shape: expected one of box, sphere, capsule, got 'cone'"), std::string::npos) << e;

  e = error_after("  3:\n", "  5:\n", 3);
  EXPECT_NE(e.find("robot_types.3: missing key"), std::string::npos) << e;

  e = error_after("  ltoe:\n    only_types: [4]\n", "  ltoe:\n");
  EXPECT_NE(e.find("bodies.ltoe: body exists only in types with toes"), std::string::npos) << e;

  e = error_after("      lfoot:\n        offset_from_parent_m", "      lfeet:\n        offset_from_parent_m", 4);
  EXPECT_NE(e.find("robot_types.4.overrides.lfeet: no such body"), std::string::npos) << e;

  e = error_after("rhip1, rhip2, rthigh,", "rhip1, rthigh,");
  EXPECT_NE(e.find("creation_order: body 'rhip2' is missing"), std::string::npos) << e;

  EXPECT_EQ(error_after("mass_kg: 1.2171", "mass_kg: 1.2171"), "");  // the unmodified file loads
}

TEST(RobotModelLoader, RejectsBadTypesAndFiles) {
  EXPECT_THROW(load_robot_model(yaml_path(), 5), RobotModelError);
  EXPECT_THROW(load_robot_model(yaml_path(), -1), RobotModelError);
  try {
    load_robot_model("/nonexistent/nao.yaml", 0);
    FAIL() << "no error";
  } catch (const RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/nao.yaml: cannot read"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strider::robot
