strider_add_test(behaviour SOURCES test_go_to_pose.cpp test_team_talk.cpp test_soccer.cpp DEPS strider::behaviour)
