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
  STRIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRIDER_RCSSSERVER3D="${STRIDER_RCSSSERVER3D}")

# strider::test_allocation_counter: counting replacements of the global operator new/delete
# (support/allocation_counter.hpp) for tests that prove a code path does not allocate. An OBJECT
# library: its object file goes into every program that links the target, exactly once. (From a
# static archive the linker would take the object only if something referred to it, and a
# program without the replacements would count nothing.) Link it directly (object files do not
# pass on through another library).
add_library(strider_test_allocation_counter OBJECT support/allocation_counter.cpp)
add_library(strider::test_allocation_counter ALIAS strider_test_allocation_counter)
target_include_directories(strider_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_features(strider_test_allocation_counter PUBLIC cxx_std_20)

set(STRIDER_TEST_DIRS support common sexp protocol net robot world estimation planning control policy walk motion behaviour sim
                      scenario learn train apps fuzz bench)
foreach(dir IN LISTS STRIDER_TEST_DIRS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
