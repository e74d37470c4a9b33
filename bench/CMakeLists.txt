# bench: benchmarks, never run by ctest (see bench/README.md). The shell scripts drive the
# Release binaries; offroad-search-bench is the planning-size grid search benchmark.
add_executable(offroad-search-bench search_planning_size.cpp)
target_link_libraries(offroad-search-bench PRIVATE planner_core)
target_compile_options(offroad-search-bench PRIVATE ${OFFROAD_WARNINGS})

# offroad-canvas-bench (bench/canvas_bench.cpp): frame times of the map canvas over a scripted
# sequence of pans and zooms on the demo map and ../shared/data/swellendam (rows whose raster is
# absent are skipped). Built with the GUI, not run by ctest:
#   QT_QPA_PLATFORM=offscreen build/release/bench/offroad-canvas-bench   (prints "canvas_bench" lines)
if(TARGET offroad_widgets)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)  # imported targets are directory-scoped
  set(_bench_shared_data "${OFFROAD_SHARED_DATA}")
  if(NOT _bench_shared_data)
    set(_bench_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  endif()
  add_executable(offroad-canvas-bench canvas_bench.cpp)
  set_target_properties(offroad-canvas-bench PROPERTIES AUTOMOC ON)
  target_link_libraries(offroad-canvas-bench PRIVATE offroad_widgets Qt6::Test)
  target_compile_options(offroad-canvas-bench PRIVATE ${OFFROAD_WARNINGS})
  target_compile_definitions(offroad-canvas-bench PRIVATE
    OFFROAD_SHARED_DATA_DIR="${_bench_shared_data}" OFFROAD_DEMO_DIR="${OFFROAD_DEMO_DIR}")
  add_dependencies(offroad-canvas-bench demo-map)
endif()

# offroad-cost-search-bench (bench/cost_search_bench.cpp): cost_search at planning size with
# several heuristic block sizes, flat or with a DEM (--dem). Not run by ctest.
add_executable(offroad-cost-search-bench cost_search_bench.cpp)
target_link_libraries(offroad-cost-search-bench PRIVATE planner_core)
target_compile_options(offroad-cost-search-bench PRIVATE ${OFFROAD_WARNINGS})
