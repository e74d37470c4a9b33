# bench: benchmarks, never run by ctest (see bench/README.md). The shell scripts drive the
# Release binaries; offroad-search-bench is the planning-size grid search benchmark.
add_executable(offroad-search-bench search_planning_size.cpp)
target_link_libraries(offroad-search-bench PRIVATE planner_core)
target_compile_options(offroad-search-bench PRIVATE ${OFFROAD_WARNINGS})
