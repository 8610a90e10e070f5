# Tests of the embedded simulator (the server side's tests are added beside these).
strider_add_test(sim_replay SOURCES test_dynamic_replay.cpp DEPS strider::sim strider::robot)
strider_add_test(sim_reference_runs SOURCES test_reference_runs.cpp DEPS strider::sim strider::robot)
strider_add_test(sim_physics SOURCES test_physics.cpp DEPS strider::sim strider::robot Threads::Threads)
strider_add_test(sim_monitor SOURCES test_monitor.cpp DEPS strider::sim)
strider_add_test(sim_trainer SOURCES test_trainer.cpp DEPS strider::sim)
strider_add_test(sim_perception_wire SOURCES test_perception_wire.cpp DEPS strider::sim strider::robot strider::protocol)
strider_add_benchmark(sim SOURCES bench_sim.cpp DEPS strider::sim strider::robot)
