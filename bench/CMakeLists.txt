# Benchmarks (off by default; the release preset turns them on). Google Benchmark.
find_package(benchmark REQUIRED)

add_executable(fishsim_bench step_bench.cpp)
target_link_libraries(fishsim_bench PRIVATE fish::sim benchmark::benchmark fish_warnings)

# The peer to measure against (DESIGN.md section 10), built with the same flags as fish::sim.
set(FISH_PEERS_DIR "${CMAKE_SOURCE_DIR}/../shared/bench/peers" CACHE PATH
    "Folder holding the peer implementations (ms.cpp)")
if(EXISTS "${FISH_PEERS_DIR}/ms.cpp")
  add_executable(peer_ms "${FISH_PEERS_DIR}/ms.cpp")
  target_compile_options(peer_ms PRIVATE -ffp-contract=off -fno-fast-math)
else()
  message(STATUS "bench: no peer at ${FISH_PEERS_DIR}/ms.cpp; peer_ms not built")
endif()

# Display: tessellation and headless frames (render/README.md, README "Display").
add_executable(fishsim_render_bench render_bench.cpp)
target_link_libraries(fishsim_render_bench PRIVATE fish::render_gl benchmark::benchmark fish_warnings)
target_compile_definitions(fishsim_render_bench PRIVATE GL_GLEXT_PROTOTYPES)

# The world library: many fish, threads (docs/world.md).
add_executable(fishsim_world_bench world_bench.cpp)
target_link_libraries(fishsim_world_bench PRIVATE fish::world benchmark::benchmark fish_warnings)
target_compile_definitions(fishsim_world_bench PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
