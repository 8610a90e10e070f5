strider_add_test(learn
  SOURCES test_optimizer.cpp test_optimize_config.cpp
  DEPS strider::learn yaml-cpp)
strider_add_test(learn_get_up_fitness SOURCES test_get_up_fitness.cpp DEPS strider::learn LABELS walking)
strider_add_test(learn_walk_fitness
  SOURCES test_walk_fitness.cpp
  DEPS strider::learn strider::robot)
if(TARGET test_learn_walk_fitness)  # tests can be off (the fuzz build)
  add_dependencies(test_learn_walk_fitness strider-sim)
  target_compile_definitions(test_learn_walk_fitness PRIVATE STRIDER_SIM_BIN="$<TARGET_FILE:strider-sim>")
endif()
# An MPI run with 2 ranks equals a 1-rank run (only when strider-optimize was built with MPI).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME Optimize.MpiTwoRanksEqualOneRank
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_result.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:strider-optimize>
                   ${PROJECT_SOURCE_DIR}/params/optimize/rastrigin.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_same_result)
endif()
