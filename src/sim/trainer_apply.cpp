// Applying trainer commands to the World, as the server's TrainerCommandParser does it.

#include <type_traits>

#include "strider/common/units.hpp"
#include "strider/sim/trainer.hpp"
#include "strider/sim/world.hpp"

namespace strider::sim {

std::optional<std::size_t> find_robot(const World& world, const TrainerAgent& agent) {
  for (std::size_t r = 0; r < world.robot_count(); ++r)
    if (world.team_side(r) == agent.side && world.unum(r) == agent.unum) return r;
  return std::nullopt;
}

TrainerEffect apply_trainer_command(const TrainerCommand& command, World& world, TrainerCounters& counters) {
  TrainerEffect effect;
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, AgentCommand>) {
          const auto r = find_robot(world, c.agent);
          if (!r) {
            ++counters.unknown_agents;
            return;
          }
          if (c.pos_world_p_torso_m) world.move_agent_pos(*r, *c.pos_world_p_torso_m);
          // World::move_agent takes the trainer's own angle (0 faces +y).
          if (c.move_world_p_torso_m) world.move_agent(*r, *c.move_world_p_torso_m, rad_to_deg(c.move_heading_rad) - 90.0);
        } else if constexpr (std::is_same_v<T, BallCommand>) {
          if (c.world_p_ball_m) world.set_ball(*c.world_p_ball_m);
          if (c.world_v_ball_m_s) world.set_ball_velocity(*c.world_v_ball_m_s);
        } else if constexpr (std::is_same_v<T, PlayModeCommand>) {
          world.set_play_mode(c.mode);
        } else if constexpr (std::is_same_v<T, KickOffCommand>) {
          world.set_play_mode(c.side == protocol::TeamSide::Left ? protocol::PlayMode::KickOffLeft
                                                                 : protocol::PlayMode::KickOffRight);
        } else if constexpr (std::is_same_v<T, DropBallCommand>) {
          world.set_play_mode(protocol::PlayMode::PlayOn);  // the ball stays where it is
        } else if constexpr (std::is_same_v<T, KillCommand>) {
          effect.remove_robot = find_robot(world, c.agent);
          if (!effect.remove_robot) ++counters.unknown_agents;
        } else if constexpr (std::is_same_v<T, RequestFullStateCommand>) {
          effect.request_full_state = true;
        } else if constexpr (std::is_same_v<T, GameTimeCommand>) {
          world.set_game_time(c.game_time_s);
        } else if constexpr (std::is_same_v<T, ScoreCommand>) {
          world.set_score(c.left, c.right);
        } else if constexpr (std::is_same_v<T, KillSimCommand>) {
          effect.quit = true;
        }
      },
      command);
  return effect;
}

}  // namespace strider::sim
