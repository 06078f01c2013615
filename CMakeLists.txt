cmake_minimum_required(VERSION 3.25)
project(fishsim VERSION 0.1.0 LANGUAGES CXX)

# Options. Benchmarks are off in the test build (docs/architecture.md section 1).
option(FISH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FISH_BUILD_BENCH "Build the Google Benchmark target" OFF)
option(FISH_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Sanitizers for every target, e.g. -DFISH_SANITIZE=address,undefined (tools/test.sh's build/asan
# and the asan preset). Any report is fatal: UBSan does not recover (docs/testing.md).
set(FISH_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
if(FISH_SANITIZE)
  add_compile_options(-fsanitize=${FISH_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FISH_SANITIZE})
endif()
# libFuzzer: every target gets the fuzzer's coverage instrumentation, so that one build serves
# the fuzz targets and the sanitizer suite (tools/reliability.sh); fuzz/ links the fuzzer itself.
if(FISH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FISH_BUILD_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for first-party targets only (linked PRIVATE).
add_library(fish_warnings INTERFACE)
target_compile_options(fish_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(world)
add_subdirectory(tune)
add_subdirectory(render)
add_subdirectory(tools)
if(FISH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FISH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FISH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
