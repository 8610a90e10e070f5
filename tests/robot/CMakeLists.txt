# Test support: the RSG evaluator that reads the server's model files (tests only).
add_library(strider_test_rsg STATIC rsg_scene.cpp)
target_include_directories(strider_test_rsg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(strider_test_rsg PUBLIC cxx_std_20)

strider_add_test(robot_model
  SOURCES test_rsg_scene.cpp test_rsg_check.cpp test_robot_model_loader.cpp test_inertia.cpp
  DEPS strider::robot strider_test_rsg)

strider_add_test(robot_kinematics
  SOURCES test_kinematics.cpp test_kinematics_recorded.cpp
  DEPS strider::robot strider::test_allocation_counter)

strider_add_benchmark(robot_kinematics
  SOURCES bench_kinematics.cpp
  DEPS strider::robot)

strider_add_test(leg_ik
  SOURCES test_leg_ik.cpp
  DEPS strider::robot strider::test_allocation_counter)
