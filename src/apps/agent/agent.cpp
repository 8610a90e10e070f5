#include "agent.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "stand_tick.hpp"
#include "strider/net/connection.hpp"
#include "strider/protocol/effector_writer.hpp"
#include "strider/protocol/perception_decoder.hpp"

namespace strider::agent {

namespace {

using protocol::PlayMode;

// The play modes in which the server accepts (beam ...).
bool beam_allowed(PlayMode m) {
  return m == PlayMode::BeforeKickOff || m == PlayMode::GoalLeft || m == PlayMode::GoalRight;
}

void send_command(net::Connection& conn, protocol::EffectorWriter& writer, const protocol::EffectorCommand& cmd) {
  std::string_view message;
  if (const auto err = writer.write(cmd, message))
    throw AgentError("cannot write a message: " + std::string(err.message));
  conn.send(message);
}

}  // namespace

SessionSummary run_session(const AgentConfig& config, const PostureParams& posture,
                           const control::JointServoLimits& limits, const SessionLimits& stop) {
  net::ConnectionOptions options;
  options.connect_timeout_s = config.server.connect_timeout_s;
  options.read_timeout_s = config.server.read_timeout_s;
  options.write_timeout_s = config.server.write_timeout_s;
  options.keep_newest = config.server.keep_newest;
  net::Connection conn(config.server.host, static_cast<std::uint16_t>(config.server.port), options);

  protocol::EffectorWriter writer;
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  StandTick tick(posture, limits);
  const bool sync = config.server.mode == SyncMode::Sync;

  protocol::EffectorCommand scene;
  scene.scene.emplace();
  if (!scene.scene->rsg_path.assign(config.rsg)) throw AgentError("scene path '" + config.rsg + "' is too long");
  scene.scene->robot_type = config.robot_type;
  send_command(conn, writer, scene);

  protocol::InitRequest init;
  init.unum = config.unum;
  if (!init.team_name.assign(config.team)) throw AgentError("team name '" + config.team + "' is too long");

  SessionSummary summary;
  bool init_sent = false;
  int unum = config.unum;
  PlayMode play_mode = PlayMode::Unknown;
  std::optional<PlayMode> beamed_in;  // the beam play mode we already beamed in
  std::optional<double> first_time_s;

  for (;;) {
    const std::string_view frame = conn.receive();
    protocol::EffectorCommand cmd;
    if (const auto err = decoder.decode(frame, perception)) {
      if (summary.decode_failures++ == 0)
        std::fprintf(stderr, "strider-agent: a perception did not decode (byte %zu: %.*s); answering without commands\n",
                     err.offset, static_cast<int>(err.message.size()), err.message.data());
    } else {
      if (perception.has_game_state) {
        play_mode = perception.game.play_mode;
        if (perception.game.unum) unum = *perception.game.unum;
      }
      if (perception.has_time && !first_time_s) first_time_s = perception.sim_time_s;
      if (perception.has_accel && perception.accel_m_s2.norm() > 0.0)
        summary.torso_tilt_rad = std::acos(std::clamp(perception.accel_m_s2.z() / perception.accel_m_s2.norm(), -1.0, 1.0));
      summary.foot_force_z_n = 0.0;
      for (const protocol::FootContact& f : perception.foot)
        if (f.contact) summary.foot_force_z_n += f.force_n.z();
      if (!init_sent) {
        cmd.init = init;
        init_sent = true;
      } else {
        cmd = tick.step(perception);
        if (!beam_allowed(play_mode)) {
          beamed_in.reset();
        } else if (beamed_in != play_mode && unum >= 1 && unum <= static_cast<int>(kTeamSize)) {
          const auto k = static_cast<std::size_t>(unum - 1);
          cmd.beam = protocol::BeamRequest{config.start.x_m[k], config.start.y_m[k], config.start.rot_rad[k]};
          beamed_in = play_mode;
        }
      }
    }
    cmd.syn = sync;
    send_command(conn, writer, cmd);
    ++summary.cycles;
    summary.frames_skipped = conn.frames_skipped();
    if (stop.cycles && summary.cycles >= *stop.cycles) return summary;
    if (stop.seconds && first_time_s && perception.sim_time_s - *first_time_s >= *stop.seconds - 1e-9) return summary;
  }
}

}  // namespace strider::agent
