strider_add_test(common SOURCES test_frames.cpp test_joints.cpp test_threads.cpp DEPS strider::common)
strider_add_test(common_params SOURCES test_params.cpp DEPS strider::common)
