# A program that uses fishsim's libraries (docs/install.md). Two ways to get them:
#   installed:        cmake -S examples/embed -B build/embed -DCMAKE_PREFIX_PATH=PREFIX
#   from the source:  cmake -S examples/embed -B build/embed -DFISHSIM_SOURCE_DIR=/path/to/fishsim
cmake_minimum_required(VERSION 3.25)
project(fishsim_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(FISHSIM_SOURCE_DIR "" CACHE PATH "fishsim's source tree, to build it here (add_subdirectory)")
if(FISHSIM_SOURCE_DIR)
  # As a subproject fishsim builds only its libraries without rendering (no GL, GLFW, ImGui).
  add_subdirectory(${FISHSIM_SOURCE_DIR} fishsim)
else()
  find_package(fishsim 0.1 REQUIRED)
endif()

add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE fishsim::world)
