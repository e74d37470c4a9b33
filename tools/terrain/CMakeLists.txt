# offroad-landcover-synth: a stand-in ESA-WorldCover-coded land-cover raster from an RGB
# orthophoto (colour rules), for maps without a real land-cover product. Not installed.
add_executable(offroad-landcover-synth landcover_from_ortho.cpp)
target_compile_features(offroad-landcover-synth PRIVATE cxx_std_20)
target_compile_options(offroad-landcover-synth PRIVATE ${OFFROAD_WARNINGS})
target_link_libraries(offroad-landcover-synth PRIVATE GDAL::GDAL)

# offroad-terrain-bench: Terrain::load / LandCover::load times and memory for a map's frame.
add_executable(offroad-terrain-bench terrain_bench.cpp)
target_compile_options(offroad-terrain-bench PRIVATE ${OFFROAD_WARNINGS})
target_link_libraries(offroad-terrain-bench PRIVATE planner_core)
