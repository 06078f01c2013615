# The fishsim command-line program and its display module: the only place where config, render
# and GLFW meet.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

configure_file(fishsim/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/fishsim/version.h @ONLY)

# What render, view and the Python module's render() share: a running scenario (LiveSim), its
# trails and cameras, the display options and the painter. No GLFW or ImGui.
add_library(fishsim_scene STATIC
  fishsim/live_sim.cpp
  fishsim/trails.cpp
  fishsim/school_camera.cpp
  fishsim/display_options.cpp
  fishsim/fish_painter.cpp
)
target_include_directories(fishsim_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fishsim_scene PUBLIC fish::sim fish::config fish::world fish::render_gl
                                           CLI11::CLI11 PRIVATE fish_warnings)

# Line charts and plot drawing into CPU images (tune, sweep, render's --plot). No GL.
add_library(fishsim_plot STATIC fishsim/plot_draw.cpp fishsim/line_chart.cpp)
target_include_directories(fishsim_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fishsim_plot PUBLIC fish::render_surface PRIVATE fish_warnings)

add_executable(fishsim
  fishsim/main.cpp
  fishsim/cmd_info.cpp
  fishsim/cmd_swim.cpp
  fishsim/cmd_stable_dt.cpp
  fishsim/demo_swim.cpp
  fishsim/cmd_run.cpp
  fishsim/cmd_gait_table.cpp
  fishsim/cmd_bench.cpp
  fishsim/cmd_tune.cpp
  fishsim/cmd_sweep.cpp
  fishsim/cmd_compare.cpp
  fishsim/csv_compare.cpp
  fishsim/cmd_display.cpp
  fishsim/cmd_init.cpp
  fishsim/cmd_fourier.cpp
  fishsim/scenario_templates.cpp
)
target_include_directories(fishsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fishsim PRIVATE fishsim_plot fish::sim fish::config fish::world fish::tune
                                      CLI11::CLI11 nlohmann_json::nlohmann_json fish_warnings)
# fish::tune's module lookup (ModuleCandidates, LoadModuleEntry) finds the display module too.
target_include_directories(fishsim PRIVATE ${PROJECT_SOURCE_DIR}/tune/src)

# render and view, with the GL, EGL, GLFW and Dear ImGui libraries, in a module of their own that
# the program loads when one of them runs (fishsim/display_commands.h): linked into the program,
# those libraries cost every start about 2 ms. Built and installed beside fish::tune's modules
# (cmake/FishModule.cmake).
fish_add_module(fishsim_display
  fishsim/display_entry.cpp
  fishsim/cmd_render.cpp
  fishsim/cmd_view.cpp
  fishsim/video_writer.cpp
  fishsim/trajectory_plot.cpp
)
target_include_directories(fishsim_display PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The viewer: GLFW (only here) and Dear ImGui with its GLFW and OpenGL 3 backends.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
target_link_libraries(fishsim_display PRIVATE fishsim_scene fishsim_plot fish::render_gl glfw
                                              PkgConfig::IMGUI OpenGL::GLX CLI11::CLI11 fish_warnings)
add_dependencies(fishsim fishsim_display)
fish_module_paths(fishsim_display FISHSIM_DISPLAY display_paths)
set_property(SOURCE fishsim/cmd_display.cpp APPEND PROPERTY COMPILE_DEFINITIONS ${display_paths})
