# behaviour: what the robot should do from the world state (walk to a pose and face the ball;
# soccer: roles, dribbling, set plays, team talk), as a walk request.
strider_add_library(behaviour
  SOURCES go_to_pose.cpp soccer.cpp team_talk.cpp
  DEPS strider::world strider::walk strider::protocol strider::common)
