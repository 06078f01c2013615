# fish::world: the run loop as a library (docs/architecture.md section 11): every fish of a
# scenario, the stepping loop (oneTBB threads), streaming meters, trajectory and summary writers,
# checkpoints. Above sim and config, below the front ends (fishsim, tests, later tune and Python).
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(fish_world
  src/beat_meter.cpp
  src/energy_budget.cpp
  src/path_meter.cpp
  src/swimmer.cpp
  src/world.cpp
  src/trajectory_writer.cpp
  src/summary.cpp
  src/checkpoint.cpp
  src/run.cpp
)
add_library(fish::world ALIAS fish_world)
add_library(fishsim::world ALIAS fish_world)  # the installed package's name
target_include_directories(fish_world PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:include>)
set_target_properties(fish_world PROPERTIES EXPORT_NAME world)
target_link_libraries(fish_world PUBLIC fish::sim fish::config nlohmann_json::nlohmann_json
                                 PRIVATE TBB::tbb fish_warnings)
# The meters' figures follow the determinism contract too (docs/architecture.md section 4).
target_compile_options(fish_world PRIVATE -ffp-contract=off -fno-fast-math)
