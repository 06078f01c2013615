# cmake --install: the fishsim program, the libraries and their headers, the shipped fish and
# scenarios under share/fishsim, the Python module, and the CMake package fishsim
# (find_package(fishsim) -> fishsim::sim, fishsim::config, fishsim::world, fishsim::render...).
# docs/install.md describes the layout.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FISH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fishsim)
# The libraries built, and what the package's config file must find for them.
set(fish_targets fish_warnings fish_sim)
set(fish_headers sim)
if(FISH_BUILD_CONFIG)
  list(APPEND fish_targets fish_config)
  list(APPEND fish_headers config)
endif()
if(FISH_BUILD_WORLD)
  list(APPEND fish_targets fish_world)
  list(APPEND fish_headers world)
endif()
if(FISH_BUILD_RENDER)
  list(APPEND fish_targets fish_render_surface fish_render_gl fish_render)
  list(APPEND fish_headers render)
endif()

# fish_warnings is only a PRIVATE compile flag set, exported because a static library names it.
install(TARGETS ${fish_targets} EXPORT fishsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(lib IN LISTS fish_headers)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT fishsimTargets NAMESPACE fishsim:: DESTINATION ${FISH_CMAKE_DIR})

# The data: shipped fish files and scenarios; the scenarios name their fish as ../fish/NAME.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/fish ${PROJECT_SOURCE_DIR}/config/scenarios
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fishsim)
if(FISH_BUILD_TOOLS)
  install(TARGETS fishsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fishsimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fishsimConfig.cmake
                              INSTALL_DESTINATION ${FISH_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fishsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fishsimConfig.cmake
              ${PROJECT_BINARY_DIR}/fishsimConfigVersion.cmake
        DESTINATION ${FISH_CMAKE_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/FishPackage.cmake)
