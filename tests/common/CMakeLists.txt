strider_add_test(common SOURCES test_frames.cpp test_joints.cpp DEPS strider::common)
