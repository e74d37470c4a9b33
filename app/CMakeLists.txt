# Executables: offroad-plan (CLI), offroad-bench (benchmarks) and offroad-planner (GUI).
find_package(CLI11 CONFIG REQUIRED)

# The map options (--raster, --features, --dem, ...) and the map loading both command-line tools
# share, compiled once.
add_library(offroad_map_options STATIC cli/map_options.cpp)
target_link_libraries(offroad_map_options PUBLIC planner_core CLI11::CLI11)
target_compile_options(offroad_map_options PRIVATE ${OFFROAD_WARNINGS})

add_executable(offroad-plan
  cli/main.cpp
  cli/info_command.cpp
  cli/plan_command.cpp
  cli/grid_command.cpp
)
target_link_libraries(offroad-plan PRIVATE offroad_map_options nlohmann_json::nlohmann_json)
target_compile_options(offroad-plan PRIVATE ${OFFROAD_WARNINGS})
target_compile_definitions(offroad-plan PRIVATE OFFROAD_VERSION="${PROJECT_VERSION}")
install(TARGETS offroad-plan RUNTIME DESTINATION bin)

add_executable(offroad-bench bench/main.cpp bench/table_options.cpp bench/methods.cpp
  bench/ompl_peers.cpp bench/table.cpp bench/report.cpp bench/soak.cpp)
target_link_libraries(offroad-bench PRIVATE offroad_map_options nlohmann_json::nlohmann_json
  PkgConfig::OMPL)
target_compile_definitions(offroad-bench PRIVATE OFFROAD_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  OFFROAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(offroad-bench PRIVATE ${OFFROAD_WARNINGS})
install(TARGETS offroad-bench RUNTIME DESTINATION bin)

# offroad-planner: the Qt6 desktop application (sources in app/gui, widgets in widgets/).
file(GLOB OFFROAD_GUI_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
if(TARGET offroad_widgets AND OFFROAD_GUI_APP_SOURCES)
  add_executable(offroad-planner ${OFFROAD_GUI_APP_SOURCES})
  set_target_properties(offroad-planner PROPERTIES AUTOMOC ON)
  target_link_libraries(offroad-planner PRIVATE offroad_widgets)
  target_compile_options(offroad-planner PRIVATE ${OFFROAD_WARNINGS})
  target_compile_definitions(offroad-planner PRIVATE OFFROAD_VERSION="${PROJECT_VERSION}"
                             OFFROAD_DEMO_DIR="${OFFROAD_DEMO_DIR}")
  add_dependencies(offroad-planner demo-map)
  install(TARGETS offroad-planner RUNTIME DESTINATION bin)
endif()
