cmake_minimum_required(VERSION 3.25)
project(Strider VERSION 0.1.0 LANGUAGES CXX)

# Strider: a SimSpark (rcssserver3d) agent for the simulated NAO, with its own embedded
# simulator. One CMake library per pipeline stage; target_link_libraries is the allowed
# direction of dependency (see README.md, "Architecture").

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRIDER_WERROR "Treat warnings as errors" OFF)
option(STRIDER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STRIDER_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(STRIDER_BENCH "Build the Google Benchmark targets" ON)
option(STRIDER_TESTS "Build the tests" ON)
set(STRIDER_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Reference data: simspark/ (facts, model files, captures, reference runs) and paper/")

# The league's server for the real-server tests and tools (scripts/build-rcssserver3d.sh).
if(DEFINED ENV{STRIDER_RCSSSERVER3D})
  set(strider_rcss_default "$ENV{STRIDER_RCSSSERVER3D}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(strider_rcss_default "$ENV{XDG_CACHE_HOME}/strider/rcssserver3d")
elseif(DEFINED ENV{HOME})
  set(strider_rcss_default "$ENV{HOME}/.cache/strider/rcssserver3d")
else()
  set(strider_rcss_default "/tmp/.cache/strider/rcssserver3d")
endif()
set(STRIDER_RCSSSERVER3D "${strider_rcss_default}" CACHE PATH "rcssserver3d install prefix (scripts/build-rcssserver3d.sh)")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(Strider)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
if(STRIDER_TESTS)
  find_package(GTest REQUIRED)
endif()
if(STRIDER_BENCH)
  find_package(benchmark REQUIRED)
endif()
# The PPO trainer (strider-train, issue 8) is optional: ON when libtorch (Debian's libtorch-dev)
# is found; everything else builds without it.
find_package(Torch QUIET)
option(STRIDER_TRAIN "Build the PPO trainer (needs libtorch)" ${Torch_FOUND})
if(STRIDER_TRAIN)
  find_package(Torch REQUIRED)
endif()

strider_set_warnings()
if(STRIDER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STRIDER_FUZZ)
  # Every library is instrumented for coverage and checked by ASan/UBSan, so the fuzzers see
  # and check the code they exercise, not only their own entry points.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_custom_target(strider_fuzzers)  # every fuzz_* target (strider_add_fuzzer)
endif()

# Before src/ so that apps may register their own ctest runs.
enable_testing()
add_subdirectory(src)
# tests/ holds the unit tests, the benchmarks and the fuzzers of every stage; each kind is
# switched by its own option.
add_subdirectory(tests)
