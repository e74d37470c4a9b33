# libFuzzer targets (issue 13 point 1), built by the `fuzz` preset (clang 14 with
# -fsanitize=fuzzer-no-link,address,undefined on everything, -fsanitize=fuzzer on the targets);
# tools/fuzz.sh runs them. Seed corpora come from tests/data (fuzz/seeds.sh lists them).
foreach(target fuzz_profile fuzz_movingai fuzz_vector fuzz_raster fuzz_pairs fuzz_route fuzz_dem
               fuzz_landcover)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE planner_core)
  target_compile_options(${target} PRIVATE ${OFFROAD_WARNINGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# Project files are read by the widgets library (Qt); the preset builds it for this target.
if(TARGET offroad_widgets)
  add_executable(fuzz_project fuzz_project.cpp)
  target_link_libraries(fuzz_project PRIVATE offroad_widgets)
  target_compile_options(fuzz_project PRIVATE ${OFFROAD_WARNINGS})
  target_link_options(fuzz_project PRIVATE -fsanitize=fuzzer)
endif()
