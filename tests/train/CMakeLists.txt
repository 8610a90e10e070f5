if(NOT STRIDER_TRAIN)
  return()
endif()
strider_add_test(train
  SOURCES test_ppo_core.cpp test_ppo_learning.cpp test_ppo_ranks.cpp test_stability_env.cpp
  DEPS strider::train)
strider_add_benchmark(train SOURCES bench_train.cpp DEPS strider::train)

# strider-train's stage 2 from a stage-1 checkpoint: the COM-height output starts at the shipped
# exploration std.
if(TARGET strider-train)
  add_test(NAME Train.StageTwoStartsTheComHeightAtItsOwnStd
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stage_two_start.sh $<TARGET_FILE:strider-train>
                   ${PROJECT_SOURCE_DIR}/params/train/ppo.yaml ${PROJECT_SOURCE_DIR}/params/train/ppo_stage2.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/stage_two_start)
  set_tests_properties(Train.StageTwoStartsTheComHeightAtItsOwnStd PROPERTIES TIMEOUT 600)
endif()

# A run of strider-train on 2 MPI ranks on one machine (only when Strider was built with MPI).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND TARGET strider-train)
  add_test(NAME Train.MpiTwoRanks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_two_ranks.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:strider-train>
                   ${PROJECT_SOURCE_DIR}/params/train/ppo.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_two_ranks)
  set_tests_properties(Train.MpiTwoRanks PROPERTIES TIMEOUT 600)
endif()
