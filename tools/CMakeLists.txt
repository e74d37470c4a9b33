# Developer and benchmark tools.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mapgen/CMakeLists.txt)
  add_subdirectory(mapgen)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/terrain/CMakeLists.txt)
  add_subdirectory(terrain)
endif()

# The house rule on function size (check_function_size.py: no function over 100 lines by
# Universal Ctags end - line, no lambda nested over 3 deep) on planner_core/, widgets/ and app/,
# and the checker's own tests on tests/data/function_size/. tools/ is added before the top level
# calls enable_testing(), so it enables testing here itself.
if(OFFROAD_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    enable_testing()
    foreach(case reject accept errors)
      add_test(NAME function_size_selftest_${case}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_function_size_selftest.py ${case})
    endforeach()
    add_test(NAME function_size_rule
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_function_size.py
                     --root ${PROJECT_SOURCE_DIR})
  endif()
endif()
