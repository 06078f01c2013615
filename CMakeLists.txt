cmake_minimum_required(VERSION 3.25)
project(fishsim VERSION 0.1.0 LANGUAGES CXX)

# Options: build only what is needed (docs/install.md). Built on its own, everything is on; as a
# subproject (add_subdirectory) only the libraries without rendering, so a program that wants
# the simulation needs no GL, GLFW or ImGui. Each option needs the ones above it.
option(FISH_BUILD_CONFIG "fish::config: fish and scenario files (yaml-cpp)" ON)
option(FISH_BUILD_WORLD "fish::world: the run loop (needs config; oneTBB, nlohmann-json)" ON)
option(FISH_BUILD_RENDER "fish::render_surface and fish::render_gl (GLM, stb, OpenGL, EGL)"
       ${PROJECT_IS_TOP_LEVEL})
option(FISH_BUILD_TOOLS "the fishsim program (needs world, render; CLI11, GLFW, ImGui)"
       ${PROJECT_IS_TOP_LEVEL})
option(FISH_BUILD_PYTHON "the Python module 'fishsim' (needs world; pybind11, when found)"
       ${PROJECT_IS_TOP_LEVEL})
option(FISH_BUILD_TESTS "Build the GoogleTest suite (needs everything)" ${PROJECT_IS_TOP_LEVEL})
option(FISH_BUILD_BENCH "Build the Google Benchmark target" OFF)
option(FISH_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(FISH_INSTALL "Install the program, libraries, headers, data and CMake package"
       ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
include(cmake/FishOptions.cmake)
include(cmake/FishModule.cmake)

# Sanitizers for every target, e.g. -DFISH_SANITIZE=address,undefined (tools/test.sh's build/asan
# and the asan preset). Any report is fatal: UBSan does not recover (docs/testing.md).
set(FISH_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
set(FISH_NO_SANITIZE "" CACHE STRING "Checks of FISH_SANITIZE's left out (-fno-sanitize=...)")
if(FISH_SANITIZE)
  add_compile_options(-fsanitize=${FISH_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FISH_SANITIZE})
  if(FISH_NO_SANITIZE)
    add_compile_options(-fno-sanitize=${FISH_NO_SANITIZE})
    add_link_options(-fno-sanitize=${FISH_NO_SANITIZE})
  endif()
endif()
# libFuzzer: every target gets the fuzzer's coverage instrumentation, so that one build serves
# the fuzz targets and the sanitizer suite (tools/reliability.sh); fuzz/ links the fuzzer itself.
if(FISH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FISH_BUILD_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Not in the code no fuzz target reaches (fuzz/coverage_ignorelist.txt: the step, the world,
  # drawing, tuning, the tests), where the counters would slow the sanitizer suites 3-4 times.
  add_compile_options(-fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/coverage_ignorelist.txt)
endif()

# Warnings for first-party targets only (linked PRIVATE).
add_library(fish_warnings INTERFACE)
target_compile_options(fish_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(sim)
if(FISH_BUILD_CONFIG)
  add_subdirectory(config)
endif()
if(FISH_BUILD_WORLD)
  add_subdirectory(world)
endif()
if(FISH_BUILD_RENDER)
  add_subdirectory(render)
endif()
# fish::tune (pagmo, NLopt) serves the program and the Python module; off with both (as a
# subproject).
if(FISH_BUILD_TOOLS OR FISH_BUILD_PYTHON)
  add_subdirectory(tune)
endif()
if(FISH_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(FISH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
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
if(FISH_INSTALL)
  include(cmake/FishInstall.cmake)
endif()
