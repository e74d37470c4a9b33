# planner_core: the planning library (no Qt). Geo I/O, intermediate map, searches, export.
add_library(planner_core STATIC
  src/stats.cpp
  src/memory_budget.cpp
  src/input_file.cpp
  src/gdal_env.cpp
  src/raster.cpp
  src/frame.cpp
  src/vector_io.cpp
  src/classes.cpp
  src/classify.cpp
  src/tag_rules.cpp
  src/access.cpp
  src/way_grade.cpp
  src/crossings.cpp
  src/rasterize.cpp
  src/intermediate_map.cpp
  src/map_builder.cpp
  src/grid_writer.cpp
  src/search/occupancy.cpp
  src/search/distance_transform.cpp
  src/search/astar.cpp
  src/search/jps.cpp
  src/search/cost_search.cpp
  src/search/components.cpp
  src/search/cost_field.cpp
  src/search/cost_pricing.cpp
  src/search/cost_straighten.cpp
  src/search/block_graphs.cpp
  src/search/movingai.cpp
  src/trails/network.cpp
  src/trails/snap.cpp
  src/trails/router.cpp
  src/planner/planner.cpp
  src/planner/prepared_map.cpp
  src/planner/leg_search.cpp
  src/planner/stages.cpp
  src/planner/defaults.cpp
  src/planner/pair_sampler.cpp
  src/planner/cell_size.cpp
  src/collision/ground_check.cpp
  src/collision/passages.cpp
  src/collision/checker.cpp
  src/kinematics/vehicle.cpp
  src/kinematics/corners.cpp
  src/planner/shortcut.cpp
  src/planner/drivable.cpp
  src/planner/drivable/tagged.cpp
  src/planner/drivable/pieces.cpp
  src/planner/drivable/fillets.cpp
  src/planner/drivable/solve_piece.cpp
  src/planner/drivable/chunk_smoothing.cpp
  src/planner/drivable/assembly.cpp
  src/local/local_grid.cpp
  src/smoothing/voronoi_field.cpp
  src/smoothing/smoother.cpp
  src/route/route.cpp
  src/route/export.cpp
  src/route/pairs_csv.cpp
  src/route/metrics.cpp
  src/kinematics/curves.cpp
  src/hybrid/hybrid_astar.cpp
  src/hybrid/holonomic.cpp
  src/hybrid/motion_table.cpp
  src/hybrid/footprint_checker.cpp
  src/hybrid/heuristic.cpp
  src/hybrid/analytic_expansion.cpp
  src/hybrid/cost_model.cpp
  src/terrain/terrain.cpp
  src/terrain/landcover.cpp
  src/terrain/gdal_warp.cpp
  src/terrain/profile.cpp
  src/terrain/profile_json.cpp
  src/terrain/travel_cost.cpp
  src/terrain/route_report.cpp
  src/terrain/sampling.cpp
)
add_library(offroad::planner_core ALIAS planner_core)
target_include_directories(planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_core PUBLIC GDAL::GDAL Boost::boost Threads::Threads)
target_link_libraries(planner_core PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(planner_core PRIVATE ${OFFROAD_WARNINGS})
set_target_properties(planner_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
