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
  src/cmaes_module.cpp
  src/module_loader.cpp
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
                                PRIVATE NLopt::nlopt TBB::tbb ${CMAKE_DL_LIBS} fish_warnings)

# pagmo's CMA-ES in a module of its own, loaded by fish::tune when a search first needs it
# (src/cmaes_module.h): linking libpagmo costs every process about 50 ms at start. Built into
# BUILD/lib/fishsim and installed into PREFIX/lib/fishsim, where the program (PREFIX/bin) and the
# Python module (PREFIX/lib/python3/dist-packages) look first (cmake/FishModule.cmake). It links
# nothing of fish::tune (-z defs checks that every symbol it uses is its own or pagmo's,
# libstdc++'s, libc's).
fish_add_module(fish_tune_cmaes src/search_cmaes.cpp)
target_include_directories(fish_tune_cmaes PRIVATE
  $<TARGET_PROPERTY:fish_tune,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:fish_config,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:fish_sim,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(fish_tune_cmaes PRIVATE Pagmo::pagmo Eigen3::Eigen fish_warnings)
# UBSan's vptr check would need the typeinfo of fish::tune's classes, which live in the program
# (not exported): the module goes without that one check.
if(FISH_SANITIZE MATCHES "undefined|vptr")
  target_compile_options(fish_tune_cmaes PRIVATE -fno-sanitize=vptr)
endif()
add_dependencies(fish_tune fish_tune_cmaes)
fish_module_paths(fish_tune_cmaes FISH_TUNE_CMAES cmaes_paths)
target_compile_definitions(fish_tune PRIVATE ${cmaes_paths})

option(FISH_WITH_MPI "Spread tuning trials and sweep runs over MPI ranks when MPI is found" ON)
if(FISH_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  # MPI's calls in a module of their own (src/mpi_module.h), loaded only by a process that an
  # MPI launcher started: linking Open MPI costs every process about 3 ms at start. Built and
  # installed beside the CMA-ES module; it links nothing of fish::tune.
  fish_add_module(fish_tune_mpi src/mpi_entry.cpp)
  target_link_libraries(fish_tune_mpi PRIVATE MPI::MPI_CXX fish_warnings)
  add_dependencies(fish_tune fish_tune_mpi)
  target_sources(fish_tune PRIVATE src/mpi_module.cpp)
  fish_module_paths(fish_tune_mpi FISH_TUNE_MPI mpi_paths)
  target_compile_definitions(fish_tune PRIVATE FISH_HAVE_MPI=1 ${mpi_paths})
  # For the tests (tests/CMakeLists.txt: tune_mpi).
  set(FISH_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)
  message(STATUS "fish::tune: MPI found (${MPI_CXX_LIBRARIES}); tune and sweep run under mpirun")
else()
  message(STATUS "fish::tune: no MPI; tune and sweep run on one process")
endif()
