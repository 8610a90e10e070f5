strider_add_test(walk
  SOURCES test_command.cpp test_heading_tracker.cpp test_steering.cpp test_state_machine.cpp test_support_polygon.cpp
          test_walk_params.cpp test_walk_engine.cpp
  DEPS strider::walk strider::test_allocation_counter)
strider_add_fuzzer(steering_datagram SOURCES fuzz_steering_datagram.cpp DEPS strider::walk)
strider_add_benchmark(walk SOURCES bench_walk.cpp DEPS strider::walk)
