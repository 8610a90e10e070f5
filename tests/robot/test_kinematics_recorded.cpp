// Forward kinematics against the real server's recordings (../shared/simspark/reference/dynamic):
// each row holds the exact torso pose (from a full-state monitor frame) and the HJ angles of the
// same cycle. In the standing programs (squat, sway, arms) the feet stay flat where they landed,
// so FK's sole frames, carried into the world by the recorded torso pose, must stay put: at one
// height, in one place, level. This checks FK (geometry, axes, signs, the joint order) against
// the server itself, to within the HJ rounding (0.005 deg).
#include "strider/common/frames.hpp"
#include "strider/common/units.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider_test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace strider::robot {
namespace {

struct Row {
  std::map<std::string, std::string> cell;
  double num(const std::string& k) const { return std::stod(cell.at(k)); }
};

std::vector<Row> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  const auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::string c;
    std::stringstream ss(line);
    while (std::getline(ss, c, ',')) out.push_back(c);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
  };
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (cells.size() != header.size()) throw std::runtime_error(path.string() + ": bad row");
    Row r;
    for (std::size_t i = 0; i < header.size(); ++i) r.cell[header[i]] = cells[i];
    rows.push_back(std::move(r));
  }
  return rows;
}

struct Case {
  const char* name;
  int type;
};

class RecordedStanding : public ::testing::TestWithParam<Case> {};

TEST_P(RecordedStanding, SolesStayFlatAndInPlace) {
  const Case c = GetParam();
  const RobotModel model = load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", c.type);
  const KinematicModel kin = make_kinematic_model(model);
  const auto rows = read_csv(strider::testing::simspark_dir() / "reference/dynamic" / (std::string(c.name) + ".csv"));
  FkResult fk;
  std::array<Eigen::Vector3d, 2> first{};
  std::array<double, 2> worst_xy{0, 0}, worst_z{0, 0}, worst_tilt_deg{0, 0};
  std::array<double, 2> z_min{1, 1}, z_max{-1, -1};
  int used = 0;
  double max_hip_pitch_deg = 0.0, max_hip_roll_deg = 0.0, max_shoulder_deg = 0.0;
  for (const Row& r : rows) {
    if (r.cell.at("phase") != "program") continue;
    JointArray<double> q{};
    q.fill(0.0);
    for (const Hinge& h : model.hinges) q[index(h.id)] = deg_to_rad(r.num(std::string(names(h.id).perceptor)));
    max_hip_pitch_deg = std::max(max_hip_pitch_deg, std::abs(r.num("llj3")));
    max_hip_roll_deg = std::max(max_hip_roll_deg, std::abs(r.num("llj2")));
    max_shoulder_deg = std::max(max_shoulder_deg, std::abs(r.num("laj1")));
    forward_kinematics(kin, q, fk);
    Eigen::Matrix3d world_R_simspark;
    world_R_simspark << r.num("R11"), r.num("R12"), r.num("R13"), r.num("R21"), r.num("R22"), r.num("R23"),
        r.num("R31"), r.num("R32"), r.num("R33");
    const Eigen::Matrix3d world_R_torso = world_R_simspark * simspark_R_robot();
    const Eigen::Vector3d world_p_torso(r.num("x"), r.num("y"), r.num("z"));
    for (std::size_t s = 0; s < 2; ++s) {
      const BodyPose& sole = fk.sole(s == 0 ? Side::Left : Side::Right);
      const Eigen::Vector3d p = world_p_torso + world_R_torso * sole.torso_p_body_m;
      const Eigen::Vector3d up = world_R_torso * sole.torso_R_body * Eigen::Vector3d::UnitZ();
      if (used == 0) first[s] = p;
      worst_xy[s] = std::max(worst_xy[s], (p - first[s]).head<2>().norm());
      z_min[s] = std::min(z_min[s], p.z());
      z_max[s] = std::max(z_max[s], p.z());
      worst_tilt_deg[s] = std::max(worst_tilt_deg[s], rad_to_deg(std::acos(std::min(1.0, up.z()))));
    }
    ++used;
  }
  ASSERT_GT(used, 400);
  for (std::size_t s = 0; s < 2; ++s) {
    worst_z[s] = z_max[s] - z_min[s];
    std::printf("%s %s sole: z in [%.5f, %.5f] m, xy drift %.3f mm, tilt %.4f deg (max |hip pitch| %.1f, "
                "|hip roll| %.1f, |shoulder| %.1f deg)\n",
                c.name, s == 0 ? "left" : "right", z_min[s], z_max[s], 1e3 * worst_xy[s], worst_tilt_deg[s],
                max_hip_pitch_deg, max_hip_roll_deg, max_shoulder_deg);
    // The sole rests on the ground (z = 0, a soft contact sinks it by about a millimetre).
    EXPECT_LT(z_max[s], 0.0005);
    EXPECT_GT(z_min[s], -0.003);
    EXPECT_LT(worst_z[s], 0.0005);
    EXPECT_LT(worst_xy[s], 0.0005);
    EXPECT_LT(worst_tilt_deg[s], 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(Server, RecordedStanding,
                         ::testing::Values(Case{"squat_type0_k10", 0}, Case{"sway_type0_k10", 0},
                                           Case{"arms_type0_k10", 0}, Case{"squat_type4_k10", 4},
                                           Case{"sway_type2_k10", 2}),
                         [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace strider::robot
