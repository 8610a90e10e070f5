strider_add_test(policy
  SOURCES test_mlp.cpp test_policy_file.cpp test_residual_policy.cpp
  DEPS strider::policy strider::test_allocation_counter)
