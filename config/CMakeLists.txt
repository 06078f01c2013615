# fish::config: YAML <-> sim structs, validation with FILE:LINE:COL. yaml-cpp is PRIVATE.
find_package(yaml-cpp REQUIRED)

add_library(fish_config
  src/yaml_doc.cpp
  src/fish_yaml.cpp
  src/scenario_yaml.cpp
  src/tune_yaml.cpp
  src/cycle_yaml.cpp
  src/schedule_yaml.cpp
  src/swimmers_yaml.cpp
  src/layout.cpp
  src/base_yaml.cpp
  src/over_base_yaml.cpp
  src/search_path.cpp
  src/suggest.cpp
)
add_library(fish::config ALIAS fish_config)
add_library(fishsim::config ALIAS fish_config)  # the installed package's name
target_include_directories(fish_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:include>)
set_target_properties(fish_config PROPERTIES EXPORT_NAME config)
target_link_libraries(fish_config PUBLIC fish::sim PRIVATE yaml-cpp fish_warnings)
# The search path's data folders (fish/config/search_path.h): the installation's and the source
# tree's.
include(GNUInstallDirs)
set_source_files_properties(src/search_path.cpp PROPERTIES COMPILE_DEFINITIONS
  "FISH_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/fishsim\";FISH_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/config\"")
