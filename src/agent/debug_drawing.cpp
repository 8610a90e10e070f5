#include "strider/agent/debug_drawing.hpp"

#include <cmath>
#include <cstdio>

#include "strider/common/units.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::agent {
namespace {

constexpr double kGroundZ_m = 0.005;    // just above the grass

constexpr protocol::RgbColor kGreen{40, 200, 40}, kYellow{240, 220, 0}, kRed{230, 30, 30}, kBlue{40, 90, 255},
    kWhite{255, 255, 255}, kCyan{0, 220, 220}, kOrange{255, 140, 0};

// The plan frame (support sole at the origin) on the field.
struct PlanOnField {
  double x_m, y_m, cos_yaw, sin_yaw;
  protocol::DrawPoint at(double px, double py, double z = kGroundZ_m) const {
    return {x_m + cos_yaw * px - sin_yaw * py, y_m + sin_yaw * px + cos_yaw * py, z};
  }
};

}  // namespace

DebugDrawing::DebugDrawing(const net::UdpSenderConfig& config) : sender_(config) {}

void DebugDrawing::name_groups(int unum, bool right_team) {
  const auto name = [&](Group& g, const char* what) {
    const int n = std::snprintf(g.name.data(), g.name.size(), "strider.%c%d.%s", right_team ? 'R' : 'L', unum, what);
    g.size = n < 0 ? 0 : std::min(static_cast<std::size_t>(n), g.name.size() - 1);
  };
  name(walk_, "walk");
  name(world_, "world");
  name(skill_, "skill");
  named_unum_ = unum;
  named_right_ = right_team;
}

void DebugDrawing::flush() {
  if (buffer_.empty()) return;
  (void)sender_.send(buffer_.bytes());
  buffer_.clear();
}

void DebugDrawing::draw(const AgentTick& tick, int unum, bool right_team) {
  if (unum != named_unum_ || right_team != named_right_) name_groups(unum, right_team);
  const std::string_view walk_group = walk_.view(), world_group = world_.view(), skill_group = skill_.view();
  const world::WorldState& w = tick.world();
  const walk::WalkTelemetry& t = tick.engine().telemetry();

  if (w.localised) {  // the plan has a place on the field only once the robot has one
    // The plan frame: the torso's yaw in it is half the other foot's (the walk's torso between the
    // feet), its position the estimated COM.
    const double yaw = w.pose.theta_rad - 0.5 * t.reference.other_foot.yaw_rad;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector3d& com = t.measured.plan_p_com_m;
    const PlanOnField plan{w.pose.x_m - (c * com.x() - s * com.y()), w.pose.y_m - (s * com.x() + c * com.y()), c, s};
    const auto sole = [&](double fx, double fy, double fyaw, protocol::RgbColor colour) {
      const double fc = std::cos(fyaw), fs = std::sin(fyaw);
      std::array<protocol::DrawPoint, 4> corners{};
      const planning::FootstepParams& feet = tick.engine().config().walk.planners.footsteps;  // the robot's soles
      const double hx = 0.5 * feet.sole_length_m, hy = 0.5 * feet.sole_width_m;
      const std::array<std::array<double, 2>, 4> k{{{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}};
      for (std::size_t i = 0; i < 4; ++i)
        corners[i] = plan.at(fx + fc * k[i][0] - fs * k[i][1], fy + fs * k[i][0] + fc * k[i][1]);
      add([&](protocol::DrawBuffer& b) { return b.polygon(corners, colour, 110, walk_group); });
    };
    sole(0.0, 0.0, 0.0, kGreen);
    const walk::PlanFoot& landing = t.reference.polygon_foot;
    sole(landing.x_m, landing.y_m, landing.yaw_rad, kYellow);
    const Eigen::Vector2d& zmp = t.control.plan_p_zmp_m;
    add([&](protocol::DrawBuffer& b) { return b.point(plan.at(zmp.x(), zmp.y()), 8, kRed, walk_group); });
    const Eigen::Vector3d& planned = t.reference.plan_p_com_m;
    add([&](protocol::DrawBuffer& b) { return b.point(plan.at(planned.x(), planned.y()), 6, kBlue, walk_group); });
    add([&](protocol::DrawBuffer& b) { return b.point(plan.at(com.x(), com.y()), 6, kWhite, walk_group); });

    const protocol::DrawPoint here{w.pose.x_m, w.pose.y_m, kGroundZ_m};
    const protocol::DrawPoint ahead{w.pose.x_m + 0.3 * std::cos(w.pose.theta_rad), w.pose.y_m + 0.3 * std::sin(w.pose.theta_rad),
                                    kGroundZ_m};
    add([&](protocol::DrawBuffer& b) { return b.circle(here.x_m, here.y_m, 0.15, 2, kCyan, world_group); });
    add([&](protocol::DrawBuffer& b) { return b.line(here, ahead, 2, kCyan, world_group); });
  }
  if (w.ball_known)
    add([&](protocol::DrawBuffer& b) {
      return b.sphere({w.ball_p_m.x(), w.ball_p_m.y(), 0.042}, 0.05, kOrange, world_group);
    });
  for (std::size_t i = 0; i < w.players.size(); ++i) {
    const world::TrackedPlayer& p = w.players[i];
    if (!p.known) continue;
    const protocol::RgbColor colour = i < world::player_slot(false, 1) ? kBlue : kRed;
    add([&](protocol::DrawBuffer& b) { return b.circle(p.p_m.x(), p.p_m.y(), 0.2, 2, colour, world_group); });
  }

  char text[96];
  const WalkRequest& r = tick.request();
  const std::string_view motion = motion::motion_name(tick.motion().telemetry().kind);
  const std::string_view state = walk::state_name(t.phase.state);
  const int n = std::snprintf(text, sizeof text, "%.*s %.*s %s X %.3f Y %.3f a %.1f", static_cast<int>(motion.size()),
                              motion.data(), static_cast<int>(state.size()), state.data(),
                              r.walk ? (tick.walking_allowed() ? "walk" : "held") : "stand", r.command.step_length_m,
                              r.command.step_width_m, rad_to_deg(r.command.step_angle_rad));
  const std::string_view line(text, n < 0 ? 0 : std::min(static_cast<std::size_t>(n), sizeof text - 1));
  add([&](protocol::DrawBuffer& b) {
    return b.annotation({w.pose.x_m, w.pose.y_m, 0.7}, line, kWhite, skill_group);
  });
  if (tick.playing()) {
    // The soccer player's role and skill over the robot, and a line to where it is going.
    const behaviour::SoccerDecision& d = tick.decision();
    const int m = std::snprintf(text, sizeof text, "%s %s %.1f s", behaviour::role_name(d.role),
                                behaviour::skill_name(d.skill), d.cost_s);
    const std::string_view role(text, m < 0 ? 0 : std::min(static_cast<std::size_t>(m), sizeof text - 1));
    add([&](protocol::DrawBuffer& b) {
      return b.annotation({w.pose.x_m, w.pose.y_m, 0.85}, role, kYellow, skill_group);
    });
    add([&](protocol::DrawBuffer& b) {
      return b.line({w.pose.x_m, w.pose.y_m, 0.02}, {d.target.x_m, d.target.y_m, 0.02}, 2, kYellow, skill_group);
    });
  }

  add([&](protocol::DrawBuffer& b) { return b.swap(walk_group); });
  add([&](protocol::DrawBuffer& b) { return b.swap(world_group); });
  add([&](protocol::DrawBuffer& b) { return b.swap(skill_group); });
  flush();
}

}  // namespace strider::agent
