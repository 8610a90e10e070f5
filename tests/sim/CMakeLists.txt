# Tests of the embedded simulator (the server side's tests are added beside these).
strider_add_test(sim_replay SOURCES test_dynamic_replay.cpp DEPS strider::sim strider::robot)
strider_add_test(sim_reference_runs SOURCES test_reference_runs.cpp DEPS strider::sim strider::robot)
strider_add_test(sim_physics SOURCES test_physics.cpp DEPS strider::sim strider::robot Threads::Threads)
strider_add_test(sim_monitor SOURCES test_monitor.cpp DEPS strider::sim)
strider_add_test(sim_trainer SOURCES test_trainer.cpp DEPS strider::sim)
strider_add_test(sim_perception_wire SOURCES test_perception_wire.cpp DEPS strider::sim strider::robot strider::protocol)
strider_add_benchmark(sim SOURCES bench_sim.cpp DEPS strider::sim strider::robot)
strider_add_test(sim_server SOURCES test_server.cpp DEPS strider::sim strider::net)
# strider-sim and strider-agent as processes over TCP (both binaries built first).
if(TARGET strider-agent)
  strider_add_test(sim_server_apps SOURCES test_server_apps.cpp DEPS strider::net)
  if(TARGET test_sim_server_apps)
    target_compile_definitions(test_sim_server_apps PRIVATE STRIDER_SIM_BIN="$<TARGET_FILE:strider-sim>"
                                                            STRIDER_AGENT_BIN="$<TARGET_FILE:strider-agent>")
    add_dependencies(test_sim_server_apps strider-sim strider-agent)
  endif()
endif()
strider_add_test(sim_fast_solver SOURCES test_fast_solver.cpp DEPS strider::sim strider::robot)
