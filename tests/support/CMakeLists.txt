# The shared test helpers' own tests.
strider_add_test(support_allocation_counter SOURCES test_allocation_counter.cpp DEPS strider::test_allocation_counter)
strider_add_test(support_child_process SOURCES test_child_process.cpp)
