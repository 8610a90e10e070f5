# agent: the player's cycle around the walk as a library: the session with the server (connect,
# scene, init, beam, the sync catch-up, answer every perception), the tick (steering, the motion
# stage, the world model, the formation behaviour), the per-cycle log and the deployment
# configuration. strider-agent is its main; tests and the benchmark drive it in-process.
strider_add_library(agent
  SOURCES agent_config.cpp walk_flag.cpp agent_tick.cpp agent.cpp cycle_log.cpp debug_drawing.cpp
  DEPS strider::behaviour strider::motion strider::world strider::walk strider::policy strider::net
       strider::robot strider::protocol strider::common)
