# The Python module `fishsim` (pybind11; docs/python.md): fishsim.run, compare, render, tune and
# the step-level World, over fish::world and fish::tune. Built when pybind11 is found
# (cmake/FishOptions.cmake).
pybind11_add_module(fishsim_python
  src/module.cpp
  src/py_run.cpp
  src/py_world.cpp
  src/py_errors.cpp
  src/py_compare.cpp
  src/py_tune.cpp
  # The CLI's trajectory comparison, compiled in (a standalone file, no other part of the CLI).
  ${PROJECT_SOURCE_DIR}/tools/fishsim/csv_compare.cpp
)
target_include_directories(fishsim_python PRIVATE ${PROJECT_SOURCE_DIR}/tools)
set_target_properties(fishsim_python PROPERTIES OUTPUT_NAME fishsim)
target_link_libraries(fishsim_python PRIVATE fish::tune fish::world fish::config fish::sim
                                             fish_warnings)
# render(): the program's painter (tools/, built with it), headless through EGL.
if(TARGET fishsim_scene)
  target_sources(fishsim_python PRIVATE src/py_render.cpp)
  target_link_libraries(fishsim_python PRIVATE fishsim_scene)
  target_compile_definitions(fishsim_python PRIVATE FISHSIM_PY_RENDER=1)
endif()
target_compile_definitions(fishsim_python PRIVATE FISHSIM_VERSION="${PROJECT_VERSION}")
# Installed next to Debian's own modules (/usr/lib/python3/dist-packages for prefix /usr).
set(FISH_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix")
if(FISH_INSTALL)
  install(TARGETS fishsim_python LIBRARY DESTINATION ${FISH_PYTHON_INSTALL_DIR})
endif()
