# widgets: Qt6 Widgets library of the desktop app.
#   map/  (namespace offroad::mapview) — the map canvas: QGraphicsView over raster pixel
#         coordinates, GDAL tiles from overviews decoded off the GUI thread, LRU cache,
#         feature layers, class overlay, scale bar.
#   gui/  (namespace offroad::gui) — main window, docks, editing tools, undo commands,
#         planning on a worker thread, files and settings, the elevation profile (Qt Charts).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent Svg Positioning Charts LinguistTools Test)

file(GLOB_RECURSE OFFROAD_WIDGETS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/map/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/map/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.hpp)

if(OFFROAD_WIDGETS_SOURCES)
  add_library(offroad_widgets STATIC ${OFFROAD_WIDGETS_SOURCES})
  set_target_properties(offroad_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
  target_include_directories(offroad_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(offroad_widgets PUBLIC planner_core Qt6::Widgets Qt6::Concurrent Qt6::Svg
                        Qt6::Positioning Qt6::Charts)
  target_compile_options(offroad_widgets PRIVATE ${OFFROAD_WARNINGS})
  include(${PROJECT_SOURCE_DIR}/translations/translations.cmake)
endif()
