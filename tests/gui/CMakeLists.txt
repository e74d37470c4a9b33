# Qt Test suite of the desktop app: every tests/gui/test_*.cpp is one Qt Test executable
# (one QObject test class with QTEST_MAIN), run by ctest under QT_QPA_PLATFORM=offscreen.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)  # imported targets are directory-scoped
file(GLOB GUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB GUI_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.hpp)
# 600 s each, times tests/CMakeLists.txt's OFFROAD_TEST_TIMEOUT_SCALE under a sanitizer; Qt
# Test's own limit per test function (QTEST_FUNCTION_TIMEOUT, 300 s by default) scales with it.
math(EXPR GUI_TEST_TIMEOUT_S "600 * ${OFFROAD_TEST_TIMEOUT_SCALE}")
math(EXPR GUI_FUNCTION_TIMEOUT_MS "300000 * ${OFFROAD_TEST_TIMEOUT_SCALE}")
foreach(src ${GUI_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  set(target gui_${name})
  add_executable(${target} ${src} ${GUI_TEST_SUPPORT})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE offroad_widgets Qt6::Test)
  target_compile_options(${target} PRIVATE ${OFFROAD_WARNINGS})
  target_compile_definitions(${target} PRIVATE
    OFFROAD_SHARED_DATA_DIR="${OFFROAD_SHARED_DATA}"
    OFFROAD_DEMO_DIR="${OFFROAD_DEMO_DIR}"
    OFFROAD_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  if(name STREQUAL "test_ground_clearance")  # checks exports with the vector route checker
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/route_checker.cpp)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  endif()
  add_dependencies(${target} demo-map)
  add_test(NAME ${target} COMMAND ${target})
  set_tests_properties(${target} PROPERTIES TIMEOUT ${GUI_TEST_TIMEOUT_S}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;OFFROAD_GUI_TEST=1;QTEST_FUNCTION_TIMEOUT=${GUI_FUNCTION_TIMEOUT_MS}")
endforeach()
