# Benchmarks (off by default; the release preset turns them on). Google Benchmark.
find_package(benchmark REQUIRED)

add_executable(fishsim_bench step_bench.cpp dense_tu_peer.cpp)
target_link_libraries(fishsim_bench PRIVATE fish::sim fish::config benchmark::benchmark fish_warnings)
# The implicit midpoint against Tu's scheme on cruise.yaml's fish (config/fish/tu_25cm.yaml).
target_compile_definitions(fishsim_bench PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(fishsim_bench PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)  # semi_implicit.h

# The step is measured in the same run, as ratios (tools/bench.sh): Tu's semi-implicit step
# against symplectic Euler and against the straightforward peer (dense_tu_peer.h: Tu's scheme
# written the plain way on the same body), the lighthill step against the tu step
# (docs/results.md, Speed).

# The same body as a MuJoCo model, for tools/bench_mujoco.sh (MuJoCo itself is not linked).
add_executable(fishsim_mjcf mjcf_fish.cpp)
target_link_libraries(fishsim_mjcf PRIVATE fish::sim fish_warnings)

# Display: tessellation and headless frames (render/README.md, docs/display.md).
add_executable(fishsim_render_bench render_bench.cpp)
target_link_libraries(fishsim_render_bench PRIVATE fish::render_gl benchmark::benchmark fish_warnings)
target_compile_definitions(fishsim_render_bench PRIVATE GL_GLEXT_PROTOTYPES)

# The world library: many fish, threads (docs/world.md).
add_executable(fishsim_world_bench world_bench.cpp)
target_link_libraries(fishsim_world_bench PRIVATE fish::world benchmark::benchmark fish_warnings)
target_compile_definitions(fishsim_world_bench PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
