# Test suite: GoogleTest for planner_core and the CLI (Qt Test for the GUI comes with it).
find_package(GTest REQUIRED)
include(GoogleTest)

set(OFFROAD_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Third-party data (../shared/data); tests that need it skip when it is absent")

# Sanitizer builds run the tests several times slower (ASan + UBSan about 2-5x, TSan 5-15x): every
# time limit below, and the GUI tests', is multiplied by this factor there.
set(OFFROAD_TEST_TIMEOUT_SCALE 1)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
  set(OFFROAD_TEST_TIMEOUT_SCALE 6)
elseif(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  set(OFFROAD_TEST_TIMEOUT_SCALE 4)
endif()
math(EXPR CORE_TEST_TIMEOUT_S "600 * ${OFFROAD_TEST_TIMEOUT_SCALE}")

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(planner_core_tests ${CORE_TEST_SOURCES})
target_link_libraries(planner_core_tests PRIVATE planner_core GTest::gtest_main)
# White-box tests may include private headers under planner_core/src.
target_include_directories(planner_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner_core/src)
target_link_libraries(planner_core_tests PRIVATE PkgConfig::OMPL)
target_compile_options(planner_core_tests PRIVATE ${OFFROAD_WARNINGS})
target_compile_definitions(planner_core_tests PRIVATE
  OFFROAD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  OFFROAD_SHARED_DATA_DIR="${OFFROAD_SHARED_DATA}"
  OFFROAD_PLAN_EXE="$<TARGET_FILE:offroad-plan>"
  OFFROAD_MAPGEN_EXE="$<TARGET_FILE:offroad-mapgen>"
  OFFROAD_ROUTE_CHECK_EXE="$<TARGET_FILE:offroad-route-check>"
  OFFROAD_DEMO_DIR="${OFFROAD_DEMO_DIR}")
add_dependencies(planner_core_tests offroad-plan offroad-mapgen offroad-route-check demo-map)
gtest_discover_tests(planner_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${CORE_TEST_TIMEOUT_S})

# The generator's own structural checker (pure Python) on the demo map.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME mapgen_check_demo
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/mapgen/check_map.py ${OFFROAD_DEMO_DIR})
endif()

# The vector route checker as a command for the benchmarks (not installed); its tests are
# RouteCheck* in planner_core_tests.
add_executable(offroad-route-check route_check_main.cpp core/route_checker.cpp)
target_link_libraries(offroad-route-check PRIVATE planner_core)
target_compile_options(offroad-route-check PRIVATE ${OFFROAD_WARNINGS})

# Issue 26: windows of the raw Krems OSM extract (../shared/data/krems/krems.osm.gz) planned as a
# user would and judged by an independent check on the true geometry (tests/osm_window_check.py,
# GDAL/GEOS through Debian's python3-gdal: the system python3, whatever python CMake found).
find_program(OFFROAD_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(OFFROAD_SYSTEM_PYTHON3)
  math(EXPR OSM_WINDOW_TIMEOUT_S "300 * ${OFFROAD_TEST_TIMEOUT_SCALE}")
  foreach(window "station;15.636;48.409" "east;15.655;48.40")
    list(GET window 0 name)
    list(GET window 1 lon)
    list(GET window 2 lat)
    add_test(NAME osm_window_krems_${name}
             COMMAND ${OFFROAD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/osm_window_check.py
                     $<TARGET_FILE:offroad-plan> ${OFFROAD_SHARED_DATA}/krems/krems.osm.gz
                     ${lon} ${lat} 1000 ${CMAKE_CURRENT_BINARY_DIR}/osm_window_krems_${name} 20 26)
    set_tests_properties(osm_window_krems_${name} PROPERTIES TIMEOUT ${OSM_WINDOW_TIMEOUT_S}
                         SKIP_REGULAR_EXPRESSION "SKIP:")
  endforeach()
  # Mountains: Andorra's extract with its SRTM tile (the terrain rules: pairs on the car ways,
  # ways engineered, their sustained grade, no route over ground steeper than the limit).
  set(ANDORRA ${OFFROAD_SHARED_DATA}/andorra)
  foreach(window "ordino;1.533;42.553" "santjulia;1.49;42.465" "canillo;1.60;42.567")
    list(GET window 0 name)
    list(GET window 1 lon)
    list(GET window 2 lat)
    add_test(NAME osm_window_andorra_${name}
             COMMAND ${OFFROAD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/osm_window_check.py
                     $<TARGET_FILE:offroad-plan> ${ANDORRA}/andorra.osm.pbf ${lon} ${lat} 1200
                     ${CMAKE_CURRENT_BINARY_DIR}/osm_window_andorra_${name} 20 26
                     --dem ${ANDORRA}/N42E001.hgt)
    set_tests_properties(osm_window_andorra_${name} PROPERTIES TIMEOUT ${OSM_WINDOW_TIMEOUT_S}
                         SKIP_REGULAR_EXPRESSION "SKIP:")
  endforeach()
  # The check's negative: a planner allowed 45 degrees crosses the steep hillsides, which the
  # check (at car4x4's 20) must report.
  add_test(NAME osm_window_andorra_check_rejects_steep_routes
           COMMAND ${OFFROAD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/osm_window_check.py
                   $<TARGET_FILE:offroad-plan> ${ANDORRA}/andorra.osm.pbf 1.60 42.567 1200
                   ${CMAKE_CURRENT_BINARY_DIR}/osm_window_andorra_negative 20 26
                   --dem ${ANDORRA}/N42E001.hgt --plan-arg --max-slope --plan-arg 45)
  set_tests_properties(osm_window_andorra_check_rejects_steep_routes PROPERTIES
                       TIMEOUT ${OSM_WINDOW_TIMEOUT_S} SKIP_REGULAR_EXPRESSION "SKIP:"
                       PASS_REGULAR_EXPRESSION "FAIL: pair [0-9]+: off the ways on ground of")
endif()

# Qt Test suite of the desktop app.
if(TARGET offroad_widgets)
  add_subdirectory(gui)
endif()

# offroad-bench table's quick mode (CI): the harness runs every method on the demo map and writes
# its table (tests/bench_table_quick.py checks the outputs, not the numbers).
if(Python3_FOUND)
  add_test(NAME bench_table_quick
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_table_quick.py
                   $<TARGET_FILE:offroad-bench> $<TARGET_FILE:offroad-route-check>
                   ${OFFROAD_DEMO_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bench_table_quick)
  math(EXPR BENCH_QUICK_TIMEOUT_S "120 * ${OFFROAD_TEST_TIMEOUT_SCALE}")
  set_tests_properties(bench_table_quick PROPERTIES TIMEOUT ${BENCH_QUICK_TIMEOUT_S})
  # Issue 13's bad-input corpus: every class of hostile file in tests/data/bad/ gives its exit
  # code and one line within 10 s and 1 GB (tests/bad_input_corpus.py).
  add_test(NAME bad_input_corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_corpus.py
                   $<TARGET_FILE:offroad-plan> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad
                   ${OFFROAD_DEMO_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bad_input_corpus)
  set_tests_properties(bad_input_corpus PROPERTIES TIMEOUT ${CORE_TEST_TIMEOUT_S})
endif()
