if(STRIDER_TESTS)
  include(GoogleTest)
endif()

# strider::testing: paths to the reference data and small helpers shared by tests,
# benchmarks and fuzzers.
add_library(strider_testing INTERFACE)
add_library(strider::testing ALIAS strider_testing)
target_include_directories(strider_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(strider_testing INTERFACE
  STRIDER_SHARED_DIR="${STRIDER_SHARED_DIR}"
  STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(STRIDER_TEST_DIRS common sexp protocol net robot estimation planning control policy walk sim
                      scenario learn train apps fuzz bench)
foreach(dir IN LISTS STRIDER_TEST_DIRS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
