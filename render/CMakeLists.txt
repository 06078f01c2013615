# fish::render: the display skin (pure CPU, surface) and the OpenGL renderer (gl). Depends on
# fish::sim (+ GLM, OpenGL, EGL, stb); never on config or GLFW (docs/architecture.md section 1).
add_library(fish_render_surface
  src/bezier.cpp
  src/skin_layout.cpp
  src/skin_mesh.cpp
  src/skin_lod.cpp
)
add_library(fish::render_surface ALIAS fish_render_surface)
add_library(fishsim::render_surface ALIAS fish_render_surface)  # the installed package's name
target_include_directories(fish_render_surface
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                  $<INSTALL_INTERFACE:include>)
set_target_properties(fish_render_surface PROPERTIES EXPORT_NAME render_surface)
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
add_library(fishsim::render_gl ALIAS fish_render_gl)  # the installed package's name
target_include_directories(fish_render_gl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
set_target_properties(fish_render_gl PROPERTIES EXPORT_NAME render_gl)
target_link_libraries(fish_render_gl PUBLIC fish::render_surface OpenGL::OpenGL OpenGL::EGL PRIVATE fish_warnings)

# fishsim::render in the installed package: both render libraries.
add_library(fish_render INTERFACE)
add_library(fish::render ALIAS fish_render)
add_library(fishsim::render ALIAS fish_render)  # the installed package's name
target_link_libraries(fish_render INTERFACE fish::render_gl)
set_target_properties(fish_render PROPERTIES EXPORT_NAME render)
