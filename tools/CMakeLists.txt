# The fishsim command-line program: the only place where config, render and GLFW meet.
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
  fishsim/video_writer.cpp
  fishsim/plot_draw.cpp
  fishsim/line_chart.cpp
  fishsim/trajectory_plot.cpp
  fishsim/cmd_render.cpp
  fishsim/cmd_view.cpp
  fishsim/cmd_init.cpp
  fishsim/cmd_fourier.cpp
  fishsim/scenario_templates.cpp
)
target_include_directories(fishsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fishsim PRIVATE fishsim_scene fish::sim fish::config fish::world fish::tune fish::render_gl CLI11::CLI11 nlohmann_json::nlohmann_json fish_warnings)

# The viewer: GLFW (only here) and Dear ImGui with its GLFW and OpenGL 3 backends.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
target_link_libraries(fishsim PRIVATE glfw PkgConfig::IMGUI OpenGL::GLX ${CMAKE_DL_LIBS})
