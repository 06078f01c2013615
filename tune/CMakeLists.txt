# fish::tune: tuning scenario values for an objective (docs/tuning.md). Above fish::world (each
# trial is a world run) and below the front ends. The optimizers come from pagmo 2 (CMA-ES) and
# NLopt (Nelder-Mead, Sbplx); trials run in parallel on oneTBB, and over MPI ranks when CMake
# finds MPI (optional: libopenmpi-dev; FISH_WITH_MPI=OFF builds without it; docs/tuning.md, MPI).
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
  src/trial_codec.cpp
  src/ranks.cpp
  src/sweep.cpp
  src/sweep_outputs.cpp
)
add_library(fish::tune ALIAS fish_tune)
target_include_directories(fish_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fish_tune PUBLIC fish::world fish::config nlohmann_json::nlohmann_json
                                PRIVATE Pagmo::pagmo NLopt::nlopt TBB::tbb fish_warnings)

option(FISH_WITH_MPI "Spread tuning trials and sweep runs over MPI ranks when MPI is found" ON)
if(FISH_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(fish_tune PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fish_tune PRIVATE FISH_HAVE_MPI=1)
  # For the tests (tests/CMakeLists.txt: tune_mpi).
  set(FISH_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)
  message(STATUS "fish::tune: MPI found (${MPI_CXX_LIBRARIES}); tune and sweep run under mpirun")
else()
  message(STATUS "fish::tune: no MPI; tune and sweep run on one process")
endif()
