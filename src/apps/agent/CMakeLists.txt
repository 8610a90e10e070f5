# strider-agent. Its session code is a small library of its own so that tests and the benchmark
# can drive the tick and load the agent's parameter files in-process (tests/apps/agent).
add_library(strider_agent_core STATIC agent_config.cpp walk_flag.cpp agent_tick.cpp agent.cpp cycle_log.cpp)
add_library(strider::agent_core ALIAS strider_agent_core)
target_include_directories(strider_agent_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strider_agent_core PUBLIC strider::common strider::protocol strider::net strider::robot
                                                strider::policy strider::walk strider::motion strider::world)

add_executable(strider-agent main.cpp)
target_link_libraries(strider-agent PRIVATE strider::agent_core Boost::program_options)
