# libFuzzer targets (issue 13 point 1), built by the `fuzz` preset (clang 14 with
# -fsanitize=fuzzer-no-link,address,undefined on everything, -fsanitize=fuzzer on the targets);
# tools/fuzz.sh runs them. Seed corpora come from tests/data (fuzz/seeds.sh lists them).
foreach(target fuzz_profile fuzz_movingai fuzz_vector fuzz_raster)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE planner_core)
  target_compile_options(${target} PRIVATE ${OFFROAD_WARNINGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
