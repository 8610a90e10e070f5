# Helpers shared by every stage's CMakeLists.txt.

function(strider_set_warnings)
  add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
                      -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
  if(STRIDER_WERROR)
    add_compile_options(-Werror)
  endif()
endfunction()

# strider_add_library(<stage> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Defines strider_<stage> and the alias strider::<stage>. Public headers live in
# include/strider/<stage>/.
function(strider_add_library stage)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(strider_${stage} ${A_SOURCES})
  add_library(strider::${stage} ALIAS strider_${stage})
  target_include_directories(strider_${stage} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_compile_features(strider_${stage} PUBLIC cxx_std_20)
  target_link_libraries(strider_${stage} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  set_target_properties(strider_${stage} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# strider_add_test(<name> SOURCES ... DEPS ...)
# A GoogleTest executable test_<name>, registered with ctest. Tests find the reference data
# through STRIDER_SHARED_DIR and the project's own config/params through STRIDER_SOURCE_DIR
# (both compile definitions, overridable by the environment variables of the same names).
function(strider_add_test name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT STRIDER_TESTS)
    return()
  endif()
  add_executable(test_${name} ${A_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${A_DEPS} strider::testing GTest::gtest GTest::gtest_main)
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  gtest_discover_tests(test_${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${A_TIMEOUT} LABELS "${A_LABELS}")
endfunction()

# strider_add_benchmark(<name> SOURCES ... DEPS ...): a Google Benchmark executable bench_<name>.
function(strider_add_benchmark name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  if(STRIDER_BENCH)
    add_executable(bench_${name} ${A_SOURCES})
    target_link_libraries(bench_${name} PRIVATE ${A_DEPS} strider::testing benchmark::benchmark)
  endif()
endfunction()

# strider_add_fuzzer(<name> SOURCES ... DEPS ...): a libFuzzer executable fuzz_<name> (clang only).
function(strider_add_fuzzer name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  if(STRIDER_FUZZ)
    add_executable(fuzz_${name} ${A_SOURCES})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${name} PRIVATE ${A_DEPS})
    add_dependencies(strider_fuzzers fuzz_${name})
  endif()
endfunction()
