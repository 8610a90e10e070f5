strider_add_test(world SOURCES test_world_model.cpp test_moving_point.cpp
                 DEPS strider::world strider::scenario strider::test_allocation_counter LABELS walking)
