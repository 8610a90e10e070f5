strider_add_library(policy
  SOURCES mlp.cpp policy_file.cpp residual_policy.cpp
  DEPS strider::common Eigen3::Eigen)
