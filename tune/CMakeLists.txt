# fish::tune: tuning scenario values for an objective (docs/tuning.md). Above fish::world (each
# trial is a world run) and below the front ends. The optimizers come from pagmo 2 (CMA-ES) and
# NLopt (Nelder-Mead, Sbplx); trials run in parallel on oneTBB.
find_package(Pagmo REQUIRED)
find_package(NLopt REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(fish_tune
  src/space.cpp
  src/search.cpp
  src/search_cmaes.cpp
  src/search_nlopt.cpp
  src/objective.cpp
  src/effort_meter.cpp
  src/trial.cpp
  src/tuner.cpp
  src/outputs.cpp
)
add_library(fish::tune ALIAS fish_tune)
target_include_directories(fish_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fish_tune PUBLIC fish::world fish::config nlohmann_json::nlohmann_json
                                PRIVATE Pagmo::pagmo NLopt::nlopt TBB::tbb fish_warnings)
