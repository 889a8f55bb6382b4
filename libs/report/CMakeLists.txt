# Results for people and programs: JSON, text tables, SVG figures, and the files they go to.
# No core logic here.
find_package(fmt REQUIRED)
add_library(trustalloc_report
  src/json_report.cpp
  src/negotiation_report.cpp
  src/svg_plot.cpp
  src/table.cpp
  src/team_summary.cpp
  src/write_file.cpp
)
add_library(trustalloc::report ALIAS trustalloc_report)
target_include_directories(trustalloc_report PUBLIC include)
target_link_libraries(trustalloc_report PUBLIC trustalloc::core nlohmann_json::nlohmann_json
                                        PRIVATE fmt::fmt trustalloc_warnings)
