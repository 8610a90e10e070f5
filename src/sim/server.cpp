#include "strider/sim/server.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "strider/net/frame_server.hpp"
#include "strider/net/net_error.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/sexp/sexp.hpp"
#include "strider/sim/monitor.hpp"

namespace strider::sim {
namespace {

using Clock = std::chrono::steady_clock;
using protocol::TeamSide;

// rcssserver3d (measured, sync mode; tests/sim/test_session_start.cpp): a new robot's first
// perception comes with the third step after its (scene) was read; for the fourth the server
// waits for that agent's (syn) at most kFirstAnswerWait_s, and from then on for as long as it
// takes. An agent alone on the server that does not answer its first perception gets the next
// one a second later, unasked.
constexpr int kSilentSteps = 2;
constexpr double kFirstAnswerWait_s = 1.0;
constexpr double kPollSlice_s = 0.002;     // longest single wait, so both ports stay served
constexpr std::chrono::microseconds kCycle{20'000};

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// An (init ...) waiting for its cycle: the server realises it as an action, one cycle late like
// every effector, so its number shows in the second perception after the one it answered.
struct PendingInit {
  protocol::TeamName team;
  int unum = 0;
};

struct Agent {
  net::ClientId client;
  std::optional<RobotIndex> robot;
  std::optional<PendingInit> init;
  int cycles = 0;        // steps since the robot was created
  Clock::time_point first_perception;  // when its first perception was sent
  bool synced = false;   // (syn) since the last step
  Clock::time_point last_heard;
};

struct Monitor {
  net::ClientId client;
  MonitorWriter writer;
  bool full_state_pending = true;
};

// The scene file of (scene ...): nao_hetero.rsg takes the robot type, nao.rsg is type 0.
std::optional<int> scene_robot_type(const sexp::Node& scene) {
  if (scene.size() < 2 || !scene.child(1).is_atom()) return std::nullopt;
  const std::string_view path = scene.child(1).text();
  const auto ends_with = [&](std::string_view s) { return path.size() >= s.size() && path.substr(path.size() - s.size()) == s; };
  if (ends_with("nao_hetero.rsg")) {
    int type = 0;
    if (scene.size() >= 3 && (!scene.child(2).is_atom() || sexp::to_int(scene.child(2), type))) return std::nullopt;
    if (type < 0 || type >= kRobotTypeCount) return std::nullopt;
    return type;
  }
  if (ends_with("nao.rsg")) return 0;
  return std::nullopt;
}

}  // namespace

struct Server::Impl {
  ServerOptions options;
  std::array<robot::RobotModel, kRobotTypeCount> models;
  World world;
  net::FrameServer agent_port;
  net::FrameServer monitor_port;
  std::vector<Agent> agents;
  std::vector<Monitor> monitors;
  ServerStats stats;

  sexp::Document agent_doc;
  sexp::Document trainer_doc;
  std::vector<TrainerCommand> trainer_commands;
  MonitorSnapshot snapshot;
  std::string monitor_text;
  int score_left = 0;
  int score_right = 0;
  bool quit = false;

  explicit Impl(ServerOptions o)
      : options(std::move(o)),
        models(load_models(options.robot_model_path)),
        world(options.world),
        agent_port(listen(options.bind_address, options.agent_port, "agent")),
        monitor_port(listen(options.bind_address, options.monitor_port, "monitor")) {
    if (options.monitor_interval_cycles < 1)
      throw std::runtime_error("monitor interval " + std::to_string(options.monitor_interval_cycles) +
                               " cycles is outside [1, inf)");
    if (!(options.agent_timeout_s > 0.0))
      throw std::runtime_error("agent timeout " + std::to_string(options.agent_timeout_s) + " s must be > 0");
  }

  static std::array<robot::RobotModel, kRobotTypeCount> load_models(const std::filesystem::path& path) {
    return {robot::load_robot_model(path, 0), robot::load_robot_model(path, 1), robot::load_robot_model(path, 2),
            robot::load_robot_model(path, 3), robot::load_robot_model(path, 4)};
  }

  static net::FrameServer listen(const std::string& address, std::uint16_t port, std::string_view what) {
    try {
      return net::FrameServer(net::FrameServerOptions{.bind_address = address, .port = port});
    } catch (const net::NetError& e) {
      throw std::runtime_error("cannot listen for " + std::string(what) + "s on " + address + ":" +
                               std::to_string(port) + ": " + e.what());
    }
  }

  Agent* find_agent(net::ClientId id) {
    for (Agent& a : agents)
      if (a.client == id) return &a;
    return nullptr;
  }

  // Removes an agent and its robot; the World's later robot indices shift down by one.
  void drop_agent(net::ClientId id) {
    const auto it = std::find_if(agents.begin(), agents.end(), [&](const Agent& a) { return a.client == id; });
    if (it == agents.end()) return;
    if (it->robot) {
      const RobotIndex gone = *it->robot;
      world.remove_robot(gone);
      for (Agent& a : agents)
        if (a.robot && *a.robot > gone) --*a.robot;
    }
    agents.erase(it);
    ++stats.agents_dropped;
  }

  // ---- agent port ------------------------------------------------------------------------------

  void send_perception(const Agent& a) {
    if (a.robot) agent_port.send(a.client, world.perception_text(*a.robot));
  }

  void handle_agent_frame(Agent& a, std::string_view message) {
    a.last_heard = Clock::now();
    if (agent_doc.parse(message)) {
      ++stats.ignored_agent_messages;
      return;
    }
    bool created = false;
    for (const sexp::Node p : agent_doc.root().children()) {
      if (!p.is_list()) continue;
      const std::string_view name = p.head();
      if (name == "scene") {
        const auto type = scene_robot_type(p);
        if (a.robot || !type || world.robot_count() >= kMaxRobots) {
          ++stats.ignored_agent_messages;
          continue;
        }
        a.robot = world.add_robot(models[static_cast<std::size_t>(*type)]);
        a.cycles = 0;
        created = true;
      } else if (name == "init") {
        if (!a.robot || world.team_side(*a.robot) || a.init) {
          ++stats.ignored_agent_messages;
          continue;
        }
        int unum = 0;
        std::string_view team;
        for (const sexp::Node q : p.children()) {
          if (!q.is_list() || q.size() < 2 || !q.child(1).is_atom()) continue;
          if (q.head() == "unum" && sexp::to_int(q.child(1), unum)) unum = 0;
          if (q.head() == "teamname") team = q.child(1).text();
        }
        if (team.empty() || unum < 0) {
          ++stats.ignored_agent_messages;
          continue;
        }
        a.init = PendingInit{};
        a.init->team.assign(team);
        a.init->unum = unum;
      } else if (name == "syn") {
        a.synced = true;
      }
    }
    // Everything else is effectors, read by the World as the server reads them.
    if (a.robot && !created) world.set_command_text(*a.robot, message);
  }

  void handle_agent_event(const net::ServerEvent& e) {
    switch (e.kind) {
      case net::ServerEventKind::Connected:
        agents.push_back(Agent{e.client, std::nullopt, std::nullopt, 0, {}, false, Clock::now()});
        ++stats.agents_connected;
        break;
      case net::ServerEventKind::Frame:
        if (Agent* a = find_agent(e.client)) handle_agent_frame(*a, e.frame);
        break;
      case net::ServerEventKind::Disconnected:
        drop_agent(e.client);
        break;
    }
  }

  // ---- monitor port ----------------------------------------------------------------------------

  void fill_snapshot() {
    MonitorGame& g = snapshot.game;
    g.game_time_s = world.game_time_s();
    g.half = g.game_time_s < 300.0 ? 1 : 2;  // RuleHalfTime 300 s
    g.play_mode = world.play_mode();
    g.score_left = score_left;
    g.score_right = score_right;
    g.team_left.assign(world.referee().team_name(TeamSide::Left));
    g.team_right.assign(world.referee().team_name(TeamSide::Right));
    snapshot.world_T_ball = Eigen::Isometry3d(Eigen::Translation3d(world.ball()));
    snapshot.robots.resize(world.robot_count());
    for (RobotIndex r = 0; r < world.robot_count(); ++r) {
      MonitorRobot& m = snapshot.robots[r];
      m.robot_type = world.robot_type(r);
      m.side = world.team_side(r);
      m.unum = m.side ? world.unum(r) : 0;
      const RobotTruth& truth = world.truth(r);
      for (const robot::BodyId b : monitor_body_order(m.robot_type)) {
        const BodyState& s = truth.body[robot::index(b)];
        Eigen::Isometry3d& t = m.world_T_body[robot::index(b)];
        t.setIdentity();
        t.linear() = s.world_R_simspark;
        t.translation() = s.world_p_m;
      }
    }
  }

  void send_monitor(Monitor& m) {
    m.writer.write(snapshot, m.full_state_pending, monitor_text);
    m.full_state_pending = false;
    monitor_port.send(m.client, monitor_text);
    ++stats.monitor_messages;
  }

  void handle_trainer_message(std::string_view message) {
    parse_trainer_message(message, trainer_doc, trainer_commands, stats.trainer);
    for (const TrainerCommand& c : trainer_commands) {
      if (const auto* score = std::get_if<ScoreCommand>(&c)) {
        score_left = score->left;
        score_right = score->right;
      }
      const TrainerEffect effect = apply_trainer_command(c, world, stats.trainer);
      if (effect.request_full_state)
        for (Monitor& m : monitors) m.full_state_pending = true;
      if (effect.quit) quit = true;
      if (effect.remove_robot) {
        const auto it = std::find_if(agents.begin(), agents.end(), [&](const Agent& a) { return a.robot == effect.remove_robot; });
        if (it != agents.end()) {
          const net::ClientId id = it->client;
          agent_port.close(id);
          drop_agent(id);
        }
      }
    }
  }

  // Serves the monitor port until nothing is ready (or waits up to timeout_s for one event).
  void service_monitors(double timeout_s) {
    while (auto e = monitor_port.poll(timeout_s)) {
      timeout_s = 0.0;
      switch (e->kind) {
        case net::ServerEventKind::Connected: {
          monitors.push_back(Monitor{e->client, MonitorWriter{}, true});
          ++stats.monitors_connected;
          fill_snapshot();
          send_monitor(monitors.back());  // the full state comes at once, as on the server
          break;
        }
        case net::ServerEventKind::Frame:
          handle_trainer_message(e->frame);
          break;
        case net::ServerEventKind::Disconnected:
          std::erase_if(monitors, [&](const Monitor& m) { return m.client == e->client; });
          break;
      }
    }
  }

  // ---- the cycle -------------------------------------------------------------------------------

  // Sync mode: whether the next step waits for this agent's (syn). Not before its robot's first
  // perception; after it at most kFirstAnswerWait_s; from then on until it comes.
  static bool awaited(const Agent& a, Clock::time_point now) {
    if (!a.robot || a.synced || a.cycles <= kSilentSteps) return false;
    return a.cycles > kSilentSteps + 1 || seconds(now - a.first_perception) <= kFirstAnswerWait_s;
  }
  bool all_synced() const {
    const Clock::time_point now = Clock::now();
    return std::none_of(agents.begin(), agents.end(), [&](const Agent& a) { return awaited(a, now); });
  }
  bool any_robot() const {
    return std::any_of(agents.begin(), agents.end(), [](const Agent& a) { return a.robot.has_value(); });
  }

  void drop_silent_agents() {
    const Clock::time_point now = Clock::now();
    std::vector<net::ClientId> silent;
    for (const Agent& a : agents)
      // Past its first answer's window (before it, the agent may have been silent since its scene).
      if (awaited(a, now) && a.cycles > kSilentSteps + 1 && seconds(now - a.last_heard) > options.agent_timeout_s)
        silent.push_back(a.client);
    for (const net::ClientId id : silent) {
      agent_port.close(id);
      drop_agent(id);
      ++stats.agents_timed_out;
    }
  }

  // Serves both ports until the next step is due; false if the server should stop.
  bool wait_for_step(const std::atomic<bool>& stop, Clock::time_point tick) {
    const bool sync = options.mode == StepMode::Sync;
    for (;;) {
      if (stop.load() || quit) return false;
      const Clock::time_point now = Clock::now();
      const bool paced = !sync || !any_robot();
      if (paced ? now >= tick : all_synced()) return true;
      const double slice = paced ? std::min(kPollSlice_s, seconds(tick - now)) : kPollSlice_s;
      if (auto e = agent_port.poll(std::max(0.0, slice))) handle_agent_event(*e);
      service_monitors(0.0);
      if (sync) drop_silent_agents();
    }
  }

  void step() {
    world.step();
    ++stats.cycles;
    for (Agent& a : agents) {
      if (!a.robot) continue;
      a.synced = false;
      ++a.cycles;
      if (a.cycles > kSilentSteps) send_perception(a);
      if (a.cycles == kSilentSteps + 1) a.first_perception = Clock::now();
    }
    // Inits that came before this step act now: the next perception announces the number.
    for (Agent& a : agents) {
      if (!a.robot || !a.init) continue;
      const Admission admission = world.init_robot(*a.robot, a.init->team.view(), a.init->unum);
      if (!admission.admitted) {
        ++stats.inits_refused;
        std::fprintf(stderr, "strider-sim: init refused: %s\n", admission.refusal.c_str());
      }
      a.init.reset();
    }
    if (!monitors.empty() && stats.cycles % static_cast<std::uint64_t>(options.monitor_interval_cycles) == 0) {
      fill_snapshot();
      for (Monitor& m : monitors) send_monitor(m);
    }
  }

  StopReason run(const std::atomic<bool>& stop) {
    const Clock::time_point start = Clock::now();
    Clock::time_point tick = start + kCycle;
    while (wait_for_step(stop, tick)) {
      // Trainer commands that arrived before the last (syn) act before this step.
      service_monitors(0.0);
      if (quit) break;
      step();
      // Real time: the next tick 20 ms after this one; after falling behind, no burst to catch
      // up. Sync mode: the pace (used only while no robot is connected) restarts from now.
      const Clock::time_point now = Clock::now();
      tick += kCycle;
      if (tick < now - kCycle || tick > now + kCycle) tick = now + kCycle;
    }
    stats.busy_s += seconds(Clock::now() - start);
    return quit ? StopReason::KillSim : StopReason::Stopped;
  }
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Server::~Server() = default;
std::uint16_t Server::agent_port() const { return impl_->agent_port.port(); }
std::uint16_t Server::monitor_port() const { return impl_->monitor_port.port(); }
StopReason Server::run(const std::atomic<bool>& stop) { return impl_->run(stop); }
const ServerStats& Server::stats() const { return impl_->stats; }
const World& Server::world() const { return impl_->world; }

}  // namespace strider::sim
