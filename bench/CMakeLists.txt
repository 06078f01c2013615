# Benchmarks (off by default; the release preset turns them on). Google Benchmark.
find_package(benchmark REQUIRED)

add_executable(fishsim_bench step_bench.cpp)
target_link_libraries(fishsim_bench PRIVATE fish::sim fish::config benchmark::benchmark fish_warnings)
# The implicit midpoint against Tu's scheme on cruise.yaml's fish (config/fish/tu_25cm.yaml).
target_compile_definitions(fishsim_bench PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The step is measured against itself in the same run, as ratios (tools/bench.sh): Tu's
# semi-implicit step against symplectic Euler, the lighthill step against the tu step
# (docs/results.md, Speed). No external peer implementation is built.

# Display: tessellation and headless frames (render/README.md, docs/display.md).
add_executable(fishsim_render_bench render_bench.cpp)
target_link_libraries(fishsim_render_bench PRIVATE fish::render_gl benchmark::benchmark fish_warnings)
target_compile_definitions(fishsim_render_bench PRIVATE GL_GLEXT_PROTOTYPES)

# The world library: many fish, threads (docs/world.md).
add_executable(fishsim_world_bench world_bench.cpp)
target_link_libraries(fishsim_world_bench PRIVATE fish::world benchmark::benchmark fish_warnings)
target_compile_definitions(fishsim_world_bench PRIVATE FISH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
