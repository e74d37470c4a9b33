# Developer and benchmark tools.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mapgen/CMakeLists.txt)
  add_subdirectory(mapgen)
endif()
