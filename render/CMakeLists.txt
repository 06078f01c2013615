# fish::render: the display skin (pure CPU, surface) and the OpenGL renderer (gl). Depends on
# fish::sim (+ GLM, OpenGL, EGL, stb); never on config or GLFW (docs/architecture.md section 1).
add_library(fish_render_surface
  src/bezier.cpp
  src/skin_layout.cpp
  src/skin_mesh.cpp
  src/skin_lod.cpp
)
add_library(fish::render_surface ALIAS fish_render_surface)
target_include_directories(fish_render_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fish_render_surface PUBLIC fish::sim PRIVATE fish_warnings)

# Images (stb) and the generated default texture: CPU only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
target_sources(fish_render_surface PRIVATE src/camera.cpp src/image.cpp src/texture.cpp)
target_link_libraries(fish_render_surface PUBLIC PkgConfig::STB PRIVATE glm::glm)

# The OpenGL 3.3 core renderer and the headless EGL context.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
add_library(fish_render_gl
  src/gl/egl_context.cpp
  src/gl/renderer.cpp
)
add_library(fish::render_gl ALIAS fish_render_gl)
target_include_directories(fish_render_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fish_render_gl PUBLIC fish::render_surface OpenGL::OpenGL OpenGL::EGL PRIVATE fish_warnings)
