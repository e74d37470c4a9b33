# offroad-mapgen: deterministic synthetic map generator (GeoTIFF + GeoJSON) for benchmarks,
# tests and the GUI demo map.
add_executable(offroad-mapgen
  main.cpp
  world.cpp
  raster.cpp
  vectors.cpp
)
target_compile_features(offroad-mapgen PRIVATE cxx_std_20)
target_compile_options(offroad-mapgen PRIVATE ${OFFROAD_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(offroad-mapgen PRIVATE GDAL::GDAL Threads::Threads)

install(TARGETS offroad-mapgen RUNTIME DESTINATION bin)
