# strider-agent: the process against a scripted server (FrameServer) replaying recorded
# perceptions; the cycle's allocation-freedom in-process (allocation counter).
strider_add_test(agent
  SOURCES test_agent.cpp
  DEPS strider::agent strider::net strider::test_allocation_counter
  TIMEOUT 120)
if(TARGET test_agent)
  target_compile_definitions(test_agent PRIVATE STRIDER_AGENT_BIN="$<TARGET_FILE:strider-agent>")
  add_dependencies(test_agent strider-agent)
endif()
# The whole agent cycle on recorded perceptions: median and 99th percentile (bench_agent_tick).
strider_add_benchmark(agent_tick SOURCES bench_agent_tick.cpp DEPS strider::agent)
# strider-agent on rcssserver3d: a full team of 11, and a robot the server refuses.
strider_add_test(agent_real_server
  SOURCES test_agent_real_server.cpp
  DEPS strider::agent strider::net strider::common
  TIMEOUT 600)
if(TARGET test_agent_real_server)
  target_compile_definitions(test_agent_real_server PRIVATE STRIDER_AGENT_BIN="$<TARGET_FILE:strider-agent>")
  add_dependencies(test_agent_real_server strider-agent)
endif()
# The agent's cycle in the embedded world: back to the formation position after an untold move.
strider_add_test(agent_in_world
  SOURCES test_agent_in_world.cpp
  DEPS strider::agent strider::scenario
  LABELS walking)
