#include "strider/agent/agent.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "strider/common/units.hpp"
#include "strider/net/connection.hpp"
#include "strider/net/net_error.hpp"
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

using Clock = std::chrono::steady_clock;

bool interrupted(const SessionLimits& stop) { return stop.interrupt != nullptr && *stop.interrupt != 0; }

// The wait for a perception is cut into slices this long, so that a stop signal (whose handler
// only sets a flag; the socket's poll resumes after it) ends a wait on a silent server promptly.
constexpr double kStopCheck_s = 0.1;

// rcssserver3d and strider-sim announce the number in the second perception after the init.
constexpr std::int64_t kMaxCyclesToNumber = 25;

// The next frame, or nullopt once a stop signal has come. A server silent for read_timeout_s in
// all is the connection's read-timeout error, reported for the whole wait.
std::optional<std::string_view> receive_unless_stopped(net::Connection& conn, double read_timeout_s,
                                                       const SessionLimits& stop) {
  double waited_s = 0.0;
  for (;;) {
    const double slice_s = std::min(kStopCheck_s, read_timeout_s - waited_s);
    try {
      return conn.receive(slice_s);
    } catch (const net::NetError& e) {
      if (interrupted(stop)) return std::nullopt;
      if (e.kind() != net::NetErrorKind::Timeout) throw;
      waited_s += slice_s;
      if (waited_s < read_timeout_s - 1e-9) continue;
      // The slice's message with the whole wait's length ("... (read timeout)[; N bytes ...]").
      const std::string what = e.what();
      constexpr std::string_view kTail = " (read timeout)";
      const std::size_t tail = what.find(kTail);
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.3g s", read_timeout_s);
      throw net::NetError(net::NetErrorKind::Timeout,
                          "no complete frame from " + conn.peer() + " within " + seconds +
                              (tail == std::string::npos ? std::string(kTail) : what.substr(tail)));
    }
  }
}

}  // namespace

void ThinkTimes::add(double seconds) {
  const double bin = std::max(0.0, seconds) / kBin_s;
  ++bins_[bin >= static_cast<double>(kBins) ? kBins : static_cast<std::size_t>(bin)];
  ++count_;
  max_s_ = std::max(max_s_, seconds);
}

double ThinkTimes::quantile_s(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::int64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::int64_t seen = 0;
  for (std::size_t i = 0; i <= kBins; ++i) {
    seen += bins_[i];
    if (seen < std::max<std::int64_t>(rank, 1)) continue;
    return i == kBins ? max_s_ : std::min(max_s_, static_cast<double>(i + 1) * kBin_s);
  }
  return max_s_;
}

SessionSummary run_session(const AgentConfig& config, AgentTick& tick, const SessionLimits& stop, CycleLog* log,
                           DebugDrawing* drawing) {
  net::ConnectionOptions options;
  options.connect_timeout_s = config.server.connect_timeout_s;
  options.read_timeout_s = config.server.read_timeout_s;
  options.write_timeout_s = config.server.write_timeout_s;
  options.keep_newest = config.server.keep_newest;
  net::Connection conn(config.server.host, static_cast<std::uint16_t>(config.server.port), options);
  // The server announces the player number once, in one perception: none is passed over until
  // it has come.
  if (options.keep_newest) conn.set_keep_newest(false);

  protocol::EffectorWriter writer;
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  const bool sync = config.server.mode == SyncMode::Sync;

  protocol::EffectorCommand scene;
  scene.scene.emplace();
  if (!scene.scene->rsg_path.assign(config.rsg)) throw AgentError("scene path '" + config.rsg + "' is too long");
  scene.scene->robot_type = config.robot_type;
  send_command(conn, writer, scene);

  protocol::InitRequest init;
  init.unum = config.unum;
  if (!init.team_name.assign(config.team)) throw AgentError("team name '" + config.team + "' is too long");
  tick.set_team(config.team, config.unum);

  SessionSummary summary;
  bool init_sent = false;
  int unum = config.unum;
  PlayMode play_mode = PlayMode::Unknown;
  // Whether we already beamed in the current beam play mode (reset when the mode allows no beam).
  bool beamed = false;
  PlayMode beamed_in = PlayMode::Unknown;
  std::optional<double> first_time_s;
  bool numbered = false;          // a GS has carried the player number
  std::optional<protocol::TeamSide> team_side;  // the GS's (team left|right), once sent
  std::optional<double> last_time_s;  // of the last decoded perception
  std::int64_t since_init = 0;    // perceptions decoded since the init was sent

  const auto finish = [&summary, &tick, &stop]() {
    const walk::WalkTelemetry& tm = tick.engine().telemetry();
    summary.walk_state = tm.phase.state;
    summary.steps = tm.phase.steps;
    const motion::MotionTelemetry& m = tick.motion().telemetry();
    summary.motion = m.kind;
    summary.falls = m.falls;
    summary.get_ups = m.get_ups;
    summary.stood_up = m.stood_up;
    if (interrupted(stop)) summary.signal = static_cast<int>(*stop.interrupt);
    return summary;
  };

  // Decodes a frame into `perception` and notes what the session keeps of it; false (counted,
  // the first one reported) if it does not decode.
  const auto take = [&](std::string_view frame) {
    if (const auto err = decoder.decode(frame, perception)) {
      if (summary.decode_failures++ == 0)
        std::fprintf(stderr, "strider-agent: a perception did not decode (byte %zu: %.*s); answering without commands\n",
                     err.offset, static_cast<int>(err.message.size()), err.message.data());
      return false;
    }
    if (perception.has_game_state) {
      play_mode = perception.game.play_mode;
      if (perception.game.team_side) {
        team_side = perception.game.team_side;
        tick.set_side(*team_side);
      }
      if (perception.game.unum) {
        unum = *perception.game.unum;
        if (!numbered) {
          tick.set_team(config.team, unum);  // the server's number (it may have picked it)
          if (unum >= 1 && unum <= static_cast<int>(kTeamSize)) {
            const auto k = static_cast<std::size_t>(unum - 1);
            tick.set_home(config.start.x_m[k], config.start.y_m[k], config.start.rot_rad[k]);
          }
        }
        if (!numbered && options.keep_newest) conn.set_keep_newest(true);
        numbered = true;
        summary.unum = unum;
      }
    }
    if (init_sent) ++since_init;
    if (perception.has_time && !first_time_s) first_time_s = perception.sim_time_s;
    if (perception.has_time && numbered && last_time_s && perception.sim_time_s - *last_time_s > 1.5 * kCycle_s)
      summary.late_cycles += std::lround((perception.sim_time_s - *last_time_s) / kCycle_s) - 1;
    if (perception.has_time) last_time_s = perception.sim_time_s;
    if (perception.has_accel && perception.accel_m_s2.norm() > 0.0)
      summary.torso_tilt_rad = std::acos(std::clamp(perception.accel_m_s2.z() / perception.accel_m_s2.norm(), -1.0, 1.0));
    summary.foot_force_z_n = 0.0;
    for (const protocol::FootContact& f : perception.foot)
      if (f.contact) summary.foot_force_z_n += f.force_n.z();
    return true;
  };

  // Sync mode: the server steps a new robot's first cycles without waiting for its agent, so
  // answers to its first perceptions can arrive after it has sent newer ones. An agent
  // that answered each perception as it came would stay behind for good: the server would step on
  // the (syn) of the answer before, and every action would land a cycle later than the walk is
  // tuned for (the in-process worlds run the server's latency exactly); over TCP against
  // strider-sim the standing robot then bobbed, and in some runs fell. So after the init the
  // agent reads without answering until the server has been silent for sync_catch_up_s (it waits
  // for us now) and answers the newest perception: from then on every step waits for the answer
  // to the newest.
  // At most kMaxCatchUpFrames (both servers step one cycle unasked): a real-time server, never
  // silent, does not hold the agent up.
  constexpr std::size_t kMaxCatchUpFrames = 50;
  bool pending = false;  // the catch-up left the newest perception to answer
  Clock::time_point arrived = Clock::now();  // when the perception being answered came
  bool decoded = false;
  for (;;) {
    if (!pending) {
      const std::optional<std::string_view> received = receive_unless_stopped(conn, config.server.read_timeout_s, stop);
      if (!received) return finish();
      arrived = Clock::now();
      decoded = take(*received);
    }
    pending = false;
    protocol::EffectorCommand cmd;
    if (decoded) {
      if (!init_sent) {
        cmd.init = init;
        init_sent = true;
      } else {
        if (!numbered && since_init > kMaxCyclesToNumber)
          throw AgentError("the server gave the robot no player number within " + std::to_string(kMaxCyclesToNumber) +
                           " cycles of the init (team " + config.team + ", unum " + std::to_string(config.unum) +
                           ", robot type " + std::to_string(config.robot_type) +
                           "): a team fields 11 numbers, at most 7 robots of one type, at least 3 types and no "
                           "two types above 9 (agent.robot_types); the server's log names the reason");
        const bool was_emergency = tick.engine().telemetry().phase.state == walk::WalkState::Emergency;
        cmd = tick.step(perception, play_mode);
        cmd.say = tick.say();
        if (log != nullptr) log->write(perception, play_mode, tick);
        if (drawing != nullptr) drawing->draw(tick, unum, team_side == protocol::TeamSide::Right);
        const walk::WalkPhase& phase = tick.engine().telemetry().phase;
        if (!was_emergency && phase.state == walk::WalkState::Emergency) {
          ++summary.emergencies;
          summary.last_emergency_cause = phase.cause;
          summary.last_emergency_time_s = perception.sim_time_s;
        }
        if (!beam_allowed(play_mode)) {
          beamed = false;
        } else if ((!beamed || beamed_in != play_mode) && numbered && unum >= 1 &&
                   unum <= static_cast<int>(kTeamSize)) {
          // Only once numbered: the server realises the init a cycle late, and its move to the
          // start slot would undo a beam sent before.
          const auto k = static_cast<std::size_t>(unum - 1);
          cmd.beam = protocol::BeamRequest{config.start.x_m[k], config.start.y_m[k], config.start.rot_rad[k]};
          tick.note_beam(config.start.x_m[k], config.start.y_m[k], config.start.rot_rad[k],
                         team_side == protocol::TeamSide::Right);
          beamed = true;
          beamed_in = play_mode;
        }
      }
    }
    cmd.syn = sync;
    try {
      send_command(conn, writer, cmd);
      if (numbered) summary.think.add(std::chrono::duration<double>(Clock::now() - arrived).count());
      if (cmd.init && sync && config.server.sync_catch_up_s > 0.0) {
        const std::size_t came = conn.receive_until_silent(config.server.sync_catch_up_s, kMaxCatchUpFrames,
                                                           [&](std::string_view frame) { decoded = take(frame); });
        pending = came > 0;  // the newest is in `perception`; `decoded` says whether it decoded
        if (came > 1) summary.sync_passed_over = static_cast<std::int64_t>(came - 1);
      }
    } catch (const net::NetError&) {
      if (interrupted(stop)) return finish();
      throw;
    }
    ++summary.cycles;
    summary.frames_skipped = conn.frames_skipped();
    if (interrupted(stop)) return finish();
    if (stop.cycles && summary.cycles >= *stop.cycles) return finish();
    if (stop.seconds && first_time_s && perception.sim_time_s - *first_time_s >= *stop.seconds - 1e-9) return finish();
  }
}

}  // namespace strider::agent
