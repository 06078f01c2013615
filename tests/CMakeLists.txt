find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, so each mirrors the source it tests.
function(fish_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fish::sim GTest::gtest_main fish_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

fish_test(model_test)
fish_test(band_ldlt_test)
fish_test(added_mass_test)
fish_test(block_band_ldlt_test)
fish_test(unit_force_test)
target_include_directories(unit_force_test PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)  # avx2.h
fish_test(water_force_test)
target_include_directories(water_force_test PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)  # avx2.h
fish_test(muscle_test)
fish_test(metrics_test)
fish_test(step_test)
fish_test(physics_test)
fish_test(controller_test)
fish_test(reactive_force_test)
fish_test(resistive_force_test)
fish_test(pectoral_fin_test)
fish_test(activation_cycle_test)
fish_test(cycle_fourier_test)

# CLI tests drive the real executable.
add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE GTest::gtest_main fish_warnings)
target_compile_definitions(cli_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>"
                                            FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(cli_test fishsim)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)

# fishsim run on good and malformed scenarios.
add_executable(scenario_cli_test scenario_cli_test.cpp)
target_link_libraries(scenario_cli_test PRIVATE GTest::gtest_main fish_warnings)
target_compile_definitions(scenario_cli_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>"
                                                     FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(scenario_cli_test fishsim)
target_include_directories(scenario_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(scenario_cli_test DISCOVERY_TIMEOUT 60)

# The malformed-input corpus (tests/malformed/): every subcommand, exit 2, the exact message.
add_executable(malformed_input_test malformed_input_test.cpp)
target_link_libraries(malformed_input_test PRIVATE GTest::gtest_main fish_warnings)
target_compile_definitions(malformed_input_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>"
                                                        FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(malformed_input_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(malformed_input_test fishsim)
gtest_discover_tests(malformed_input_test DISCOVERY_TIMEOUT 60)

add_executable(config_test config_test.cpp)
target_link_libraries(config_test PRIVATE fish::config GTest::gtest_main fish_warnings)
target_compile_definitions(config_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(config_test DISCOVERY_TIMEOUT 60)

add_executable(layout_test layout_test.cpp)
target_link_libraries(layout_test PRIVATE fish::config GTest::gtest_main fish_warnings)
gtest_discover_tests(layout_test DISCOVERY_TIMEOUT 60)

# The shipped fish and controllers, run through the world library as `fishsim run` runs them.
add_executable(water_targets_test water_targets_test.cpp)
target_link_libraries(water_targets_test PRIVATE fish::world GTest::gtest_main fish_warnings)
target_compile_definitions(water_targets_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(water_targets_test DISCOVERY_TIMEOUT 60)
add_executable(robustness_test robustness_test.cpp)
target_link_libraries(robustness_test PRIVATE fish::world GTest::gtest_main fish_warnings)
target_compile_definitions(robustness_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(robustness_test DISCOVERY_TIMEOUT 60)
add_executable(swim_behaviour_test swim_behaviour_test.cpp)
target_link_libraries(swim_behaviour_test PRIVATE fish::world GTest::gtest_main fish_warnings)
target_compile_definitions(swim_behaviour_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(swim_behaviour_test DISCOVERY_TIMEOUT 60)

# Golden-trajectory regression through the same comparison as `fishsim compare`.
add_executable(golden_test golden_test.cpp ${CMAKE_SOURCE_DIR}/tools/fishsim/csv_compare.cpp)
target_include_directories(golden_test PRIVATE ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(golden_test PRIVATE fish::world GTest::gtest_main fish_warnings)
target_compile_definitions(golden_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(golden_test DISCOVERY_TIMEOUT 60)

# The display skin (render/surface, no GL).
add_executable(skin_test skin_test.cpp)
target_link_libraries(skin_test PRIVATE fish::render_surface GTest::gtest_main fish_warnings)
target_include_directories(skin_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(skin_test DISCOVERY_TIMEOUT 60)

# The display's bounded trails of every fish (tools/fishsim/trails.cpp).
add_executable(trails_test trails_test.cpp ${CMAKE_SOURCE_DIR}/tools/fishsim/trails.cpp)
target_link_libraries(trails_test PRIVATE fish::sim GTest::gtest_main fish_warnings)
target_include_directories(trails_test PRIVATE ${CMAKE_SOURCE_DIR}/tools)
gtest_discover_tests(trails_test DISCOVERY_TIMEOUT 60)

# fishsim render and view (headless EGL; the viewer under xvfb-run).
add_executable(render_cli_test render_cli_test.cpp)
target_link_libraries(render_cli_test PRIVATE fish::render_surface GTest::gtest_main fish_warnings)
target_compile_definitions(render_cli_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>"
                                                   FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(render_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(render_cli_test fishsim)
gtest_discover_tests(render_cli_test DISCOVERY_TIMEOUT 60)

# The world library: streaming meters, many fish, threads, checkpoints (world/).
add_executable(beat_meter_test beat_meter_test.cpp)
target_link_libraries(beat_meter_test PRIVATE fish::world GTest::gtest_main fish_warnings)
gtest_discover_tests(beat_meter_test DISCOVERY_TIMEOUT 60)

add_executable(world_test world_test.cpp)
target_link_libraries(world_test PRIVATE fish::world GTest::gtest_main fish_warnings)
target_include_directories(world_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(world_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>"
                                              FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(world_test fishsim)
gtest_discover_tests(world_test DISCOVERY_TIMEOUT 60)

# The energy account of a step and the passive fish's energy (sim/src/energy.cpp), on the
# shipped fish files.
add_executable(energy_test energy_test.cpp)
target_link_libraries(energy_test PRIVATE fish::sim fish::config GTest::gtest_main fish_warnings)
target_include_directories(energy_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(energy_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(energy_test DISCOVERY_TIMEOUT 60)

add_executable(implicit_midpoint_test implicit_midpoint_test.cpp)
target_link_libraries(implicit_midpoint_test PRIVATE fish::sim fish::config GTest::gtest_main
                                                     fish_warnings)
target_include_directories(implicit_midpoint_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(implicit_midpoint_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(implicit_midpoint_test DISCOVERY_TIMEOUT 60)

# The Rosenbrock-W integrator: its order and its accuracy at 8 ms.
add_executable(rosenbrock_w_test rosenbrock_w_test.cpp)
target_link_libraries(rosenbrock_w_test PRIVATE fish::sim fish::config GTest::gtest_main
                                                fish_warnings)
target_include_directories(rosenbrock_w_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rosenbrock_w_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rosenbrock_w_test DISCOVERY_TIMEOUT 60)

# The midpoint's unit geometry, its AVX2 path against its reference (an internal header).
fish_test(unit_geometry_test)
target_include_directories(unit_geometry_test PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)

# The midpoint's fused assembly against its reference (an internal header of sim/src).
add_executable(implicit_midpoint_assembly_test implicit_midpoint_assembly_test.cpp)
target_link_libraries(implicit_midpoint_assembly_test PRIVATE fish::sim fish::config
                                                              GTest::gtest_main fish_warnings)
target_include_directories(implicit_midpoint_assembly_test PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)
target_compile_definitions(implicit_midpoint_assembly_test
                           PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(implicit_midpoint_assembly_test DISCOVERY_TIMEOUT 60)

# The documentation (tests/docs_check.sh, docs/testing.md): README.md at most 250 lines, every
# relative link and anchor of the Markdown files resolves, nothing refers to a folder outside the
# repository; and every fishsim command of a fenced sh block in README.md and docs/ still parses.
find_program(FISH_BASH bash REQUIRED)
add_test(NAME docs_links COMMAND ${FISH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.sh
                                 ${CMAKE_SOURCE_DIR})
add_test(NAME docs_commands COMMAND ${FISH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.sh
                                    ${CMAKE_SOURCE_DIR} $<TARGET_FILE:fishsim>)

# Tuning (tune/): the optimizers on standard functions, tune files, fish tuning runs.
add_executable(search_test search_test.cpp)
target_link_libraries(search_test PRIVATE fish::tune GTest::gtest_main fish_warnings)
gtest_discover_tests(search_test DISCOVERY_TIMEOUT 60)
add_executable(tune_test tune_test.cpp)
target_link_libraries(tune_test PRIVATE fish::tune GTest::gtest_main fish_warnings)
target_compile_definitions(tune_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(tune_test DISCOVERY_TIMEOUT 60)
add_executable(sweep_test sweep_test.cpp)
target_link_libraries(sweep_test PRIVATE fish::tune GTest::gtest_main fish_warnings)
target_compile_definitions(sweep_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(sweep_test DISCOVERY_TIMEOUT 60)
# The program and the Python module link neither libpagmo, whose static initialisers cost every
# start about 50 ms (tune/src/cmaes_module.h), nor Open MPI's libmpi, whose libraries cost about
# 3 ms (tune/src/mpi_module.h): a CMA-ES search and a process an MPI launcher started load them
# with their own modules.
set(fish_no_pagmo $<TARGET_FILE:fishsim>)
if(TARGET fishsim_python)
  list(APPEND fish_no_pagmo $<TARGET_FILE:fishsim_python>)
endif()
foreach(lib pagmo mpi)
  add_test(NAME links_no_${lib} COMMAND ${FISH_BASH} -c
    "for f in \"$@\"; do d=$(readelf -d \"$f\") && grep -q NEEDED <<< \"$d\" || exit 1; \
     if grep lib${lib} <<< \"$d\"; then echo \"$f links lib${lib}\"; exit 1; fi; done" _
    ${fish_no_pagmo})
endforeach()
# Nor does the program link the GL, EGL or GLFW libraries (about 2 ms a start): render and view
# load them with the display module (tools/fishsim/display_commands.h).
add_test(NAME links_no_gl COMMAND ${FISH_BASH} -c
  "d=$(readelf -d \"$1\") && grep -q NEEDED <<< \"$d\" || exit 1; \
   if grep -E 'lib(GL|EGL|OpenGL|GLX|glfw|imgui)' <<< \"$d\"; then echo \"$1 links GL\"; exit 1; fi" _
  $<TARGET_FILE:fishsim>)
find_package(nlohmann_json 3 REQUIRED)
add_executable(tune_cli_test tune_cli_test.cpp)
target_link_libraries(tune_cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main fish_warnings)
target_compile_definitions(tune_cli_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>"
                                                 FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(tune_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(tune_cli_test fishsim)
gtest_discover_tests(tune_cli_test DISCOVERY_TIMEOUT 60)
# Under MPI (when the build found it): 2 ranks on localhost give the 1-thread result.
if(FISH_MPIEXEC)
  add_test(NAME tune_mpi COMMAND ${FISH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tune_mpi_test.sh
                                 $<TARGET_FILE:fishsim> ${FISH_MPIEXEC} ${CMAKE_SOURCE_DIR})
endif()

# base: in fish and scenario files, and the search path (config/src/base_yaml.cpp).
add_executable(base_yaml_test base_yaml_test.cpp)
target_link_libraries(base_yaml_test PRIVATE fish::config GTest::gtest_main fish_warnings)
target_compile_definitions(base_yaml_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(base_yaml_test DISCOVERY_TIMEOUT 60)

# The Python module, with pytest (python/tests; docs/python.md).
if(TARGET fishsim_python)
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:fishsim_python>;FISHSIM_EXE=$<TARGET_FILE:fishsim>;FISH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()

# The installed package: cmake --install into a scratch prefix, examples/embed built against it
# and with add_subdirectory, the installed program and Python module (tests/install_check.sh).
add_test(NAME install_package COMMAND ${FISH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh
                                      ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                                      $<$<TARGET_EXISTS:fishsim_python>:${Python3_EXECUTABLE}>)
# FISH_MPI_MODULE: 1 when the build makes the MPI module (tune/CMakeLists.txt), which the
# installed tree and the package must then hold.
set_tests_properties(install_package PROPERTIES TIMEOUT 900
                     ENVIRONMENT FISH_MPI_MODULE=$<TARGET_EXISTS:fish_tune_mpi>)

# The Debian package: cpack -G DEB, its control fields and files, apt-get --simulate, and the
# unpacked program and module run (tests/deb_check.sh).
add_test(NAME deb_package COMMAND ${FISH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/deb_check.sh
                                  ${CMAKE_BINARY_DIR}
                                  $<$<TARGET_EXISTS:fishsim_python>:${Python3_EXECUTABLE}>)
set_tests_properties(deb_package PROPERTIES TIMEOUT 600
                     ENVIRONMENT FISH_MPI_MODULE=$<TARGET_EXISTS:fish_tune_mpi>)

# fishsim init: every kind's scenario runs as it is.
add_executable(init_cli_test init_cli_test.cpp)
target_link_libraries(init_cli_test PRIVATE GTest::gtest_main fish_warnings)
target_compile_definitions(init_cli_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>"
                                                 FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(init_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(init_cli_test fishsim)
gtest_discover_tests(init_cli_test DISCOVERY_TIMEOUT 60)

# Learned muscle cycles through scenario files, the world and the tuner (issue 13).
add_executable(learned_cycle_test learned_cycle_test.cpp)
target_link_libraries(learned_cycle_test PRIVATE fish::tune GTest::gtest_main fish_warnings)
target_include_directories(learned_cycle_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(learned_cycle_test PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(learned_cycle_test DISCOVERY_TIMEOUT 60)
