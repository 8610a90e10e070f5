# behaviour: what the robot should do from the world state (today: walk to a pose and face the
# ball), as a walk request.
strider_add_library(behaviour
  SOURCES go_to_pose.cpp
  DEPS strider::world strider::walk strider::common)
