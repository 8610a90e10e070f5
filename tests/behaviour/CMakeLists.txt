strider_add_test(behaviour SOURCES test_go_to_pose.cpp DEPS strider::behaviour)
