# bench: benchmarks. bench/map_build.sh measures intermediate-map build time and peak RSS;
# offroad-bench (planning benchmarks) comes with the planning issues.
#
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
