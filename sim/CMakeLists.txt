# fish::sim: the biomechanical fish. Depends on Eigen only (docs/architecture.md section 1).
add_library(fish_sim
  src/added_mass.cpp
  src/band_ldlt.cpp
  src/block_band_ldlt.cpp
  src/activation_cycle.cpp
  src/controller.cpp
  src/cycle_fourier.cpp
  src/default_fish.cpp
  src/energy.cpp
  src/energy_unit_terms.cpp
  src/gait.cpp
  src/implicit_midpoint.cpp
  src/metrics.cpp
  src/midpoint_unit.cpp
  src/model.cpp
  src/muscle.cpp
  src/pectoral_fin.cpp
  src/reactive_force.cpp
  src/resistive_force.cpp
  src/rosenbrock_w.cpp
  src/sine_drive.cpp
  src/state.cpp
  src/step.cpp
  src/step_failure.cpp
  src/unit_force.cpp
  src/unit_geometry.cpp
  src/water_force.cpp
)
add_library(fish::sim ALIAS fish_sim)
add_library(fishsim::sim ALIAS fish_sim)  # the installed package's name
target_include_directories(fish_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       $<INSTALL_INTERFACE:include>)
set_target_properties(fish_sim PROPERTIES EXPORT_NAME sim)
target_link_libraries(fish_sim PUBLIC Eigen3::Eigen PRIVATE fish_warnings)
# Determinism contract (docs/architecture.md section 4): no contraction of a*b+c into FMA, no
# fast-math.
target_compile_options(fish_sim PRIVATE -ffp-contract=off -fno-fast-math -fno-math-errno)
# (-fno-math-errno only lets sqrt compile to one instruction; IEEE results are unchanged.)
# Invariant checks are on in Debug and RelWithDebInfo.
target_compile_definitions(fish_sim PUBLIC $<$<CONFIG:Debug,RelWithDebInfo>:FISH_ENABLE_ASSERTS>)
