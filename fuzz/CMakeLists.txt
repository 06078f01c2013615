# libFuzzer targets (FISH_BUILD_FUZZ=ON, clang only): the scenario, fish-file and tune-file
# loaders and fishsim compare's CSV reader. tools/reliability.sh builds them into build/sanitize with
# FISH_SANITIZE=address,undefined, replays the corpus and runs each for a minute
# (docs/testing.md, "Fuzzing").
foreach(name scenario_fuzz fish_fuzz tune_fuzz csv_fuzz)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fish::config fish_warnings)
  target_compile_definitions(${name} PRIVATE FISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_sources(csv_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tools/fishsim/csv_compare.cpp)
target_include_directories(csv_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tools)
