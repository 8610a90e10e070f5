// The RSG evaluator used by the model check, against hand-computed values.
#include "rsg_scene.hpp"
#include "strider_test_paths.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace strider::testing::rsg {
namespace {

Environment env() {
  Environment e;
  e.types[0] = {{"a", "0.055"}, {"flag", "false"}, {"empty", ""}};
  e.types[3] = {{"a", "0.072954143"}, {"flag", "true"}, {"empty", ""}};
  e.constants["Nao.UseTexture"] = "false";
  return e;
}

TEST(RsgExpression, ArithmeticFollowsRuby) {
  const Environment e = env();
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "1 * 0.098")), 0.098);
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "-1 * 0.098")), -0.098);
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "3.14159265 * ( 351.77 / 180.0 )")),
                   3.14159265 * (351.77 / 180.0));
  EXPECT_EQ(evaluate_expression(e, "7 / 2"), "3");       // integer division
  EXPECT_EQ(evaluate_expression(e, "-7 / 2"), "-4");     // floors, as Ruby
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "7.0 / 2")), 3.5);
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "-48.0 + -1 * -47.0")), -1.0);
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "2 + 3 * 4 - 1")), 13.0);
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "1e-3 * 2")), 0.002);
  EXPECT_EQ(evaluate_expression(e, "Nao.UseTexture"), "false");
  EXPECT_DOUBLE_EQ(to_number(evaluate_expression(e, "NaoType[3]['a']")), 0.072954143);
  EXPECT_EQ(evaluate_expression(e, "NaoType[ 3 ]['flag']"), "true");
  EXPECT_THROW(evaluate_expression(e, "NaoType[0]['empty']"), std::runtime_error);
  EXPECT_THROW(evaluate_expression(e, "NaoType[1]['a']"), std::runtime_error);
  EXPECT_THROW(evaluate_expression(e, "1 +"), std::runtime_error);
  EXPECT_THROW(evaluate_expression(e, "Unknown.Name"), std::runtime_error);
}

TEST(RsgScene, EvaluatesDefsSwitchJoinImportAndPaths) {
  const auto dir = std::filesystem::temp_directory_path() / "strider_rsg_scene_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "main.rsg") << R"(; comment
(RSG 0 1)
(
  (templ $type)
  (def $x (eval 0.5 * (eval 2 + 2)))     ; nested eval
  (def $flag (eval "NaoType["$type"]['flag']"))
  (nd Space (setName space)
    (nd Transform (setName (join l part)) (setLocalPos $x 0 -1)
      (nd RigidBody (setName boxBody)))
    (switch $flag
      (true (nd Transform (setName yes)))
      (false (nd Transform (setName no))))
    (importScene rsg/agent/nao/part.rsg 7 lpart))
))";
  std::ofstream(dir / "part.rsg") << R"((RSG 0 1)
( (templ $v $other)
  (nd Transform (setName imported) (setLocalPos $v (eval -1 * $v) 0)
    (nd HingeJoint (attach ../../ $other) (setAnchor 0 0 0)))
))";
  Environment e = env();
  e.rsg_dir = dir;
  const auto root = load_scene(e, "main.rsg", {"3"});
  const Node& space = root->resolve("space");
  const Node& part = space.resolve("lpart");
  EXPECT_DOUBLE_EQ(part.number("setLocalPos", 0), 2.0);
  EXPECT_DOUBLE_EQ(part.number("setLocalPos", 2), -1.0);
  EXPECT_EQ(part.resolve("boxBody").type, "RigidBody");
  EXPECT_NO_THROW(space.resolve("yes"));
  EXPECT_THROW(space.resolve("no"), std::runtime_error);
  const Node& imported = space.resolve("imported");
  EXPECT_DOUBLE_EQ(imported.number("setLocalPos", 1), -7.0);
  std::vector<const Node*> joints;
  root->collect("HingeJoint", joints);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_EQ(&joints[0]->resolve("../../lpart"), &part);
  EXPECT_THROW(load_scene(e, "main.rsg", {}), std::runtime_error);  // templ arity
  std::filesystem::remove_all(dir);
}

TEST(RsgScene, ReadsTheServersTypeTable) {
  const TypeTable t = read_type_table(simspark_dir() / "rsg" / "robot_types.csv");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t.at(4).at("UseToe"), "true");
  EXPECT_EQ(t.at(0).at("ToeLength"), "");
  EXPECT_DOUBLE_EQ(to_number(t.at(2).at("lj5_max_abs_speed_rad_s")), 8.80667);
}

}  // namespace
}  // namespace strider::testing::rsg
