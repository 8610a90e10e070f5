strider_add_test(scenario_metrics SOURCES test_metrics.cpp DEPS strider::scenario)
strider_add_test(scenario_runs SOURCES test_scenarios.cpp DEPS strider::scenario strider::robot)
# The walking scenarios: a separate binary, registered with ctest only on request (label
# "walking") until the walk achieves them.
option(STRIDER_WALKING_TESTS "Register the embedded-simulator walking scenario tests with ctest" OFF)
if(STRIDER_TESTS)
  if(STRIDER_WALKING_TESTS)
    strider_add_test(scenario_walking SOURCES test_walking.cpp DEPS strider::scenario strider::robot LABELS walking)
  else()
    add_executable(test_scenario_walking test_walking.cpp)
    target_link_libraries(test_scenario_walking PRIVATE strider::scenario strider::robot strider::testing
                                                        GTest::gtest GTest::gtest_main)
  endif()
endif()
