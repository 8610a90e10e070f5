#include "strider/agent/cycle_log.hpp"

#include <stdexcept>
#include <string>

#include "strider/protocol/perception.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::agent {

CycleLog::CycleLog(const std::filesystem::path& dir) : file_(dir / "agent.csv"), buffer_(1 << 16) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  f_ = std::fopen(file_.c_str(), "w");
  if (f_ == nullptr) throw std::runtime_error("cannot write the cycle log " + file_.string());
  std::setvbuf(f_, buffer_.data(), _IOFBF, buffer_.size());
  std::fprintf(f_,
               "game_time_s,sim_time_s,play_mode,localised,x_m,y_m,theta_rad,position_sd_m,heading_sd_rad,landmarks_seen,"
               "landmarks_used,refixes,ball_known,ball_x_m,ball_y_m,ball_vx_m_s,ball_vy_m_s,ball_age_s,motion,lying,tilt_rad,up_x,up_y,"
               "walk_state,head_yaw_rad,head_pitch_rad,head_tracking,role,skill,claim_s,players_known,players\n");
}

CycleLog::~CycleLog() {
  if (f_ != nullptr) std::fclose(f_);
}

void CycleLog::write(const protocol::Perception& p, protocol::PlayMode mode, const AgentTick& tick) {
  const world::WorldState& w = tick.world();
  const motion::MotionTelemetry& m = tick.motion().telemetry();
  const motion::HeadTarget& h = tick.head();
  const Eigen::Vector3d up = tick.motion().detector().up().normalized();  // "up" in the torso frame
  std::fprintf(f_, "%.3f,%.3f,%.*s,%d,%.4f,%.4f,%.5f,%.4f,%.5f,%d,%d,%llu,%d,%.4f,%.4f,%.4f,%.4f,%.2f,%.*s,%.*s,%.4f,%.3f,%.3f,%.*s,%.4f,%.4f,%d,%s,%s,%.1f,%d,",
               p.game.game_time_s, p.sim_time_s, static_cast<int>(protocol::kPlayModeNames[static_cast<std::size_t>(mode)].size()),
               protocol::kPlayModeNames[static_cast<std::size_t>(mode)].data(), w.localised ? 1 : 0, w.pose.x_m, w.pose.y_m,
               w.pose.theta_rad, w.position_sd_m(), w.heading_sd_rad(), w.landmarks_seen, w.landmarks_used,
               static_cast<unsigned long long>(w.refixes), w.ball_known ? 1 : 0, w.ball_p_m.x(), w.ball_p_m.y(),
               w.ball_v_m_s.x(), w.ball_v_m_s.y(), w.ball_age_s,
               static_cast<int>(motion::motion_name(m.kind).size()), motion::motion_name(m.kind).data(),
               static_cast<int>(motion::lying_name(m.lying).size()), motion::lying_name(m.lying).data(), m.tilt_rad, up.x(),
               up.y(),
               static_cast<int>(walk::state_name(tick.engine().telemetry().phase.state).size()),
               walk::state_name(tick.engine().telemetry().phase.state).data(), h.yaw_rad, h.pitch_rad, h.tracking ? 1 : 0,
               tick.playing() ? behaviour::role_name(tick.decision().role) : "-",
               tick.playing() ? behaviour::skill_name(tick.decision().skill) : "-", tick.decision().cost_s, w.players_known);
  // The known players, space-separated: t (teammate) or o (opponent), the number, x, y, age.
  bool first = true;
  for (std::size_t i = 0; i < world::kTrackedPlayers; ++i) {
    if (!w.players[i].known) continue;
    std::fprintf(f_, "%s%c%zu:%.2f:%.2f:%.2f", first ? "" : " ", i < 11 ? 't' : 'o', i % 11 + 1, w.players[i].p_m.x(),
                 w.players[i].p_m.y(), w.players[i].age_s);
    first = false;
  }
  std::fputc('\n', f_);
}

}  // namespace strider::agent
