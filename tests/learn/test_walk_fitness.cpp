// The walk fitnesses of strider-optimize: the parameter overlay (round trip through the walk's
// schema), the rejected-candidate rule, eq. (10) on a real walk in the embedded simulator, and
// the shipped optimisation file loading against the registered fitness.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "strider/common/params.hpp"
#include "strider/common/units.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/learn/optimize_config.hpp"
#include "strider/learn/walk_fitness.hpp"
#include "strider_test_paths.hpp"
#include "../sim/test_server_support.hpp"

namespace strider::learn {
namespace {

std::string base_yaml() {
  std::ifstream in(strider::testing::source_dir() / "params/walk_hand_tuned.yaml");  // the tests' base walk
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const WalkFitnessSetup& setup() {
  static const WalkFitnessSetup s{strider::testing::source_dir() / "params",
                                  robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0),
                                  4.0, base_yaml()};
  return s;
}

WalkOutcome walk(std::vector<std::string> names, std::vector<double> values, std::uint64_t seed = 7,
                 WalkObjective objective = WalkObjective::Forward) {
  return evaluate_walk(setup(), base_yaml(), {.names = names, .values = values, .seed = seed}, objective);
}

TEST(WalkFitness, OverlayPutsEachValueAtItsKeyAndLeavesTheRest) {
  const std::vector<std::string> names{"walk.swing.height_m", "walk.torso.inclination_deg", "walk.single_support_s"};
  const std::vector<double> values{0.045, 7.5, 0.25};
  const auto p = params::load_string<control::WalkParams>(overlay_parameters(base_yaml(), names, values), "overlay");
  const auto base = params::load_string<control::WalkParams>(base_yaml(), "base");
  EXPECT_DOUBLE_EQ(p.planners.swing_height_m, 0.045);
  EXPECT_DOUBLE_EQ(p.planners.torso_inclination_rad, deg_to_rad(7.5));
  EXPECT_DOUBLE_EQ(p.planners.single_support_s, 0.25);
  EXPECT_EQ(p.planners.com_height_m, base.planners.com_height_m);
  EXPECT_EQ(p.planners.footsteps.max_step_length_m, base.planners.footsteps.max_step_length_m);
  EXPECT_EQ(p.lqg.state_weight, base.lqg.state_weight);
}

TEST(WalkFitness, TheTunedCommandIsTheLargestStep) {
  const std::vector<std::string> names{"walk.command.step_length_m", "walk.command.step_angle_deg"};
  const auto p = params::load_string<control::WalkParams>(overlay_parameters(base_yaml(), names, std::vector<double>{0.16, -25.0}), "o");
  EXPECT_DOUBLE_EQ(p.planners.default_command.step_length_m, 0.16);
  EXPECT_DOUBLE_EQ(p.planners.footsteps.max_step_length_m, 0.16);       // raised from 0.1
  EXPECT_DOUBLE_EQ(p.planners.footsteps.max_step_angle_rad, deg_to_rad(25.0));
  const auto q = params::load_string<control::WalkParams>(overlay_parameters(base_yaml(), names, std::vector<double>{0.05, 0.0}), "o");
  EXPECT_DOUBLE_EQ(q.planners.footsteps.max_step_length_m, 0.1);        // left as it is
}

TEST(WalkFitness, UnknownOrNonNumericKeysAreRefused) {
  EXPECT_TRUE(has_numeric_key(base_yaml(), "walk.com.height_m"));
  EXPECT_FALSE(has_numeric_key(base_yaml(), "walk.com.height"));
  EXPECT_FALSE(has_numeric_key(base_yaml(), "walk.model"));       // text
  EXPECT_FALSE(has_numeric_key(base_yaml(), "walk.com"));         // a block
  const std::vector<std::string> names{"walk.swing.apex_m"};
  try {
    (void)overlay_parameters(base_yaml(), names, std::vector<double>{0.1});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("walk.swing.apex_m"), std::string::npos) << e.what();
  }
}

TEST(WalkFitness, ACandidateTheWalkRefusesScoresAsAFall) {
  // A_z = 0.03 m at T_ss = 0.1 s: |A_z| (2 pi / T)^2 far above g, refused at start-up.
  const WalkOutcome o = walk({"walk.com.amplitude_m", "walk.single_support_s"}, {0.03, 0.1});
  EXPECT_TRUE(o.rejected);
  EXPECT_TRUE(o.fell);
  EXPECT_EQ(o.fitness, 100.0);
}

TEST(WalkFitness, EquationTenOnAForwardWalk) {
  // X = 0.05 m per 0.2 s step for 4 s: about 0.8 m forward (less the command lag), no fall.
  const WalkOutcome o = walk({"walk.command.step_length_m"}, {0.05});
  ASSERT_FALSE(o.rejected);
  EXPECT_FALSE(o.fell);
  EXPECT_GT(o.forward_m, 0.5);
  EXPECT_LT(o.forward_m, 1.0);
  EXPECT_LT(std::abs(o.lateral_m), 0.15);
  EXPECT_DOUBLE_EQ(o.fitness, -std::abs(o.forward_m) + std::abs(o.lateral_m));
  // The same seed gives the same walk; the sideways objective judges the same walk.
  const WalkOutcome again = walk({"walk.command.step_length_m"}, {0.05});
  EXPECT_EQ(again.fitness, o.fitness);
  const WalkOutcome side = walk({"walk.command.step_length_m"}, {0.05}, 7, WalkObjective::Sideways);
  EXPECT_DOUBLE_EQ(side.fitness, -std::abs(o.lateral_m) + std::abs(o.forward_m));
}

TEST(WalkFitness, TheShippedOptimisationFileLoadsAgainstTheRegisteredFitness) {
  register_walk_fitnesses(setup());
  const OptimizeConfig c =
      load_optimize_config((strider::testing::source_dir() / "params/optimize/walk_max_speed.yaml").string());
  EXPECT_EQ(c.fitness, "max-speed");
  EXPECT_EQ(c.parameters.size(), 8u);
  EXPECT_EQ(c.repeats, 3);
  EXPECT_TRUE(is_walk_fitness("max-speed"));
  EXPECT_FALSE(is_walk_fitness("sphere"));
}

// The default walk (params/walk.yaml) through the steered course: no fall, its speed at full
// command, the turn followed; the fitness is the weighted sum of its terms.
TEST(WalkFitness, TheCommandCourseJudgesTheDefaultWalk) {
  WalkFitnessSetup s = setup();
  s.base_yaml = read_walk_yaml(strider::testing::source_dir() / "params");
  s.course = {.speed = 1.0, .turn = 2.0, .lateral = 3.0, .emergency = 4.0};
  const WalkOutcome o = evaluate_walk(s, s.base_yaml, {.names = {}, .values = {}, .seed = 7}, WalkObjective::Course);
  ASSERT_FALSE(o.rejected);
  EXPECT_FALSE(o.fell);
  EXPECT_GT(o.course_speed_m_s, 0.4);
  EXPECT_LT(o.course_speed_m_s, 0.8);
  EXPECT_LT(o.course_turn_error_rad_s, deg_to_rad(10.0));
  EXPECT_LT(o.course_lateral_error_m_s, 0.1);
  EXPECT_DOUBLE_EQ(o.fitness, -o.course_speed_m_s + 2.0 * o.course_turn_error_rad_s + 3.0 * o.course_lateral_error_m_s +
                                  4.0 * o.emergencies);
  // A walk that cannot turn (the heading tracker off, no shortening) scores worse.
  const std::vector<std::string> names{"walk.footstep.turn_shortening_angle_deg"};
  const WalkOutcome worse =
      evaluate_walk(s, s.base_yaml, {.names = names, .values = std::vector<double>{0.0}, .seed = 7}, WalkObjective::Course);
  EXPECT_GT(worse.fitness, o.fitness);
}

// The stability course after the command course: the default walk walks its minute without a
// fall; its path speed is rewarded with the course's weight, and a walk that falls there scores
// the fall.
TEST(WalkFitness, TheStabilityCourseFollowsTheCommandCourse) {
  WalkFitnessSetup s = setup();
  s.base_yaml = read_walk_yaml(strider::testing::source_dir() / "params");
  s.course = {.speed = 1.0, .turn = 2.0, .lateral = 3.0, .emergency = 4.0, .laps = 1, .stability_s = 30.0, .stability = 5.0};
  const WalkOutcome o = evaluate_walk(s, s.base_yaml, {.names = {}, .values = {}, .seed = 7}, WalkObjective::Course);
  ASSERT_FALSE(o.rejected);
  EXPECT_FALSE(o.fell);
  EXPECT_GT(o.stability_speed_m_s, 0.3);
  EXPECT_LT(o.stability_speed_m_s, 0.8);
  EXPECT_DOUBLE_EQ(o.fitness, -o.course_speed_m_s + 2.0 * o.course_turn_error_rad_s + 3.0 * o.course_lateral_error_m_s +
                                  4.0 * o.emergencies - 5.0 * o.stability_speed_m_s);
  s.course.stability_s = 0.0;  // off: the command course alone
  const WalkOutcome alone = evaluate_walk(s, s.base_yaml, {.names = {}, .values = {}, .seed = 7}, WalkObjective::Course);
  EXPECT_EQ(alone.stability_speed_m_s, 0.0);
  EXPECT_DOUBLE_EQ(alone.course_speed_m_s, o.course_speed_m_s);
}

TEST(WalkFitness, CourseWeightsComeFromTheOptimisationFile) {
  const auto dir = strider::testing::source_dir() / "params/optimize";
  const CourseWeights w = load_course_weights((dir / "walk_command_course.yaml").string());
  EXPECT_DOUBLE_EQ(w.speed, 1.0);
  EXPECT_DOUBLE_EQ(w.emergency, 0.5);
  const CourseWeights none = load_course_weights((dir / "walk_max_speed.yaml").string());  // no block: defaults
  EXPECT_DOUBLE_EQ(none.emergency, CourseWeights{}.emergency);
  const auto bad = std::filesystem::temp_directory_path() / "strider_course_weights.yaml";
  std::ofstream(bad) << "optimize:\n  course:\n    speed: -1\n";
  try {
    (void)load_course_weights(bad.string());
    ADD_FAILURE() << "a negative weight loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ": optimize.course.speed = -1 is outside [0, 1000]");
  }
  std::ofstream(bad) << "optimize:\n  course:\n    speeed: 1\n";
  EXPECT_THROW((void)load_course_weights(bad.string()), std::runtime_error);
  std::ofstream(bad) << "optimize:\n  course:\n    laps: 2.5\n";
  EXPECT_THROW((void)load_course_weights(bad.string()), std::runtime_error);
  std::ofstream(bad) << "optimize:\n  course:\n    laps: 3\n";
  EXPECT_EQ(load_course_weights(bad.string()).laps, 3);
  const CourseWeights stability = load_course_weights((dir / "walk_stability_course.yaml").string());
  EXPECT_DOUBLE_EQ(stability.stability_s, 60.0);
  EXPECT_DOUBLE_EQ(stability.stability, 1.0);
  EXPECT_DOUBLE_EQ(w.stability_s, 0.0);  // the command course alone
  register_walk_fitnesses(setup());
  const OptimizeConfig c = load_optimize_config((dir / "walk_command_course.yaml").string());
  EXPECT_EQ(c.fitness, "command-course");
  EXPECT_TRUE(is_walk_fitness("command-course"));
}

TEST(WalkFitness, ServerListsAreParsedOrRefusedByEntry) {
  const auto servers = parse_server_list("127.0.0.1:3100:3200,sim.local:3101:3201");
  ASSERT_EQ(servers.size(), 2u);
  EXPECT_EQ(servers[0].host, "127.0.0.1");
  EXPECT_EQ(servers[0].agent_port, 3100);
  EXPECT_EQ(servers[0].monitor_port, 3200);
  EXPECT_EQ(servers[1].host, "sim.local");
  EXPECT_EQ(servers[1].monitor_port, 3201);
  for (const char* bad : {"127.0.0.1:3100", "127.0.0.1:3100:", ":3100:3200", "h:0:3200", "h:3100:70000", "h:31x:3200",
                          "127.0.0.1:3100:3200,"}) {
    try {
      (void)parse_server_list(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("HOST:AGENT_PORT:MONITOR_PORT"), std::string::npos) << e.what();
    }
  }
}

// The same candidate on strider-sim (over its agent and monitor ports) and on the embedded world:
// the same physics, so the same walk to a few centimetres over 4 s (the server's perception is
// printed with two decimals, and the placement goes through trainer moves).
TEST(WalkFitness, EvaluatesOnAServerLikeOnTheEmbeddedWorld) {
  server_test::Process sim({STRIDER_SIM_BIN, "--sync", "--agent-port", "0", "--server-port", "0", "--no-noise"});
  const auto line = sim.read_line(60.0);
  ASSERT_TRUE(line.has_value());
  unsigned agent = 0, monitor = 0;
  ASSERT_EQ(std::sscanf(line->c_str(), "strider-sim: agent port %u, monitor port %u", &agent, &monitor), 2) << *line;
  WalkFitnessSetup on_server = setup();
  on_server.servers = parse_server_list("127.0.0.1:" + std::to_string(agent) + ":" + std::to_string(monitor));
  const std::vector<std::string> names{"walk.command.step_length_m"};
  const std::vector<double> values{0.05};
  const WalkOutcome served = evaluate_walk(on_server, base_yaml(), {.names = names, .values = values, .seed = 7},
                                           WalkObjective::Forward);
  const WalkOutcome embedded = walk(names, values);
  std::printf("server: forward %.3f m, lateral %.3f m; embedded: %.3f m, %.3f m\n", served.forward_m, served.lateral_m,
              embedded.forward_m, embedded.lateral_m);
  EXPECT_FALSE(served.fell);
  EXPECT_NEAR(served.forward_m, embedded.forward_m, 0.1);
  EXPECT_NEAR(served.lateral_m, embedded.lateral_m, 0.1);
}

}  // namespace
}  // namespace strider::learn
