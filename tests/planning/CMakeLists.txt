# planning tests: planners against closed forms, finite differences and their contracts.
strider_add_test(planning SOURCES test_planners.cpp DEPS strider::planning)
