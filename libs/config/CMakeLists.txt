# YAML configuration into validated core values.
add_library(trustalloc_config
  src/config_error.cpp
  src/fault_parser.cpp
  src/negotiation_script_loader.cpp
  src/scenario_loader.cpp
  src/security_parser.cpp
  src/yaml_node.cpp
)
add_library(trustalloc::config ALIAS trustalloc_config)
target_include_directories(trustalloc_config PUBLIC include)
target_link_libraries(trustalloc_config PUBLIC trustalloc::core yaml-cpp PRIVATE trustalloc_warnings)
