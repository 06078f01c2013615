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
fish_test(unit_force_test)
fish_test(water_force_test)
fish_test(muscle_test)
fish_test(metrics_test)
fish_test(step_test)
fish_test(physics_test)

# CLI tests drive the real executable.
add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE GTest::gtest_main fish_warnings)
target_compile_definitions(cli_test PRIVATE FISHSIM_EXE="$<TARGET_FILE:fishsim>")
add_dependencies(cli_test fishsim)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)
