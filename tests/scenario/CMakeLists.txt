strider_add_test(scenario_metrics SOURCES test_metrics.cpp test_random_steering.cpp DEPS strider::scenario)
strider_add_test(scenario_runs SOURCES test_scenarios.cpp DEPS strider::scenario strider::robot)
# The residual policy in the scenarios: the stability course, a policy's effect on the walk, the
# baseline-vs-policy comparison and strider-scenario's policy options (runs the binary).
strider_add_test(scenario_policy SOURCES test_policy.cpp DEPS strider::scenario strider::robot strider::policy)
if(TARGET test_scenario_policy)
  target_compile_definitions(test_scenario_policy PRIVATE STRIDER_SCENARIO_BIN="$<TARGET_FILE:strider-scenario>")
  add_dependencies(test_scenario_policy strider-scenario)
endif()
# The walking scenarios of the walking engine in the embedded simulator (label "walking").
strider_add_test(scenario_walking SOURCES test_walking.cpp DEPS strider::scenario strider::robot LABELS walking)
# The turn scenario on the default walk, closed and open loop.
strider_add_test(scenario_turn SOURCES test_turn.cpp DEPS strider::scenario strider::robot LABELS walking)
# The server path: the monitor reader on recorded server messages, and scenarios on strider-sim
# started as a process.
if(TARGET strider-sim)
  strider_add_test(scenario_server SOURCES test_server_world.cpp DEPS strider::scenario strider::sim strider::net)
  if(TARGET test_scenario_server)
    target_compile_definitions(test_scenario_server PRIVATE STRIDER_SIM_BIN="$<TARGET_FILE:strider-sim>")
    add_dependencies(test_scenario_server strider-sim)
  endif()
endif()
# The motion stage's falls and get-ups with the shipped motions (label "walking").
strider_add_test(scenario_get_up SOURCES test_get_up.cpp DEPS strider::scenario strider::robot
                 strider::test_allocation_counter LABELS walking)
# The kick with the shipped motion (label "walking").
strider_add_test(scenario_kick SOURCES test_kick.cpp DEPS strider::scenario strider::robot
                 strider::test_allocation_counter LABELS walking)
