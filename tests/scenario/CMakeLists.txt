strider_add_test(scenario_metrics SOURCES test_metrics.cpp DEPS strider::scenario)
strider_add_test(scenario_runs SOURCES test_scenarios.cpp DEPS strider::scenario strider::robot)
# The walking scenarios of the walking engine in the embedded simulator (label "walking").
strider_add_test(scenario_walking SOURCES test_walking.cpp DEPS strider::scenario strider::robot LABELS walking)
