# Checks that the FISH_BUILD_* options fit together (docs/install.md, Build options), and finds
# pybind11 for FISH_BUILD_PYTHON: without it the module is skipped with a message, not an error.
function(fish_require option needed)
  if(${option} AND NOT ${needed})
    message(FATAL_ERROR "${option}=ON needs ${needed}=ON")
  endif()
endfunction()
fish_require(FISH_BUILD_WORLD FISH_BUILD_CONFIG)
fish_require(FISH_BUILD_TOOLS FISH_BUILD_WORLD)
fish_require(FISH_BUILD_TOOLS FISH_BUILD_RENDER)
fish_require(FISH_BUILD_PYTHON FISH_BUILD_WORLD)
fish_require(FISH_BUILD_TESTS FISH_BUILD_TOOLS)
fish_require(FISH_BUILD_BENCH FISH_BUILD_WORLD)

if(FISH_BUILD_PYTHON)
  # Debian's interpreter, which Debian's pybind11 and numpy are for, unless told otherwise
  # (another python3 first on PATH, such as pyenv's, would see neither).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "fishsim: pybind11 or Python 3 not found, the Python module is not built")
    set(FISH_BUILD_PYTHON OFF)
  endif()
endif()
# The Python module and the program's display module (tools/fishsim/display_commands.h) are
# shared objects holding the static libraries.
if(FISH_BUILD_PYTHON OR FISH_BUILD_TOOLS)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
