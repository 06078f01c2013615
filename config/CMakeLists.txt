# fish::config: YAML <-> sim structs, validation with FILE:LINE:COL. yaml-cpp is PRIVATE.
find_package(yaml-cpp REQUIRED)

add_library(fish_config
  src/yaml_doc.cpp
  src/fish_yaml.cpp
  src/scenario_yaml.cpp
  src/tune_yaml.cpp
  src/schedule_yaml.cpp
  src/swimmers_yaml.cpp
  src/layout.cpp
)
add_library(fish::config ALIAS fish_config)
target_include_directories(fish_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fish_config PUBLIC fish::sim PRIVATE yaml-cpp fish_warnings)
