# widgets: Qt6 Widgets library for the desktop app (map canvas, layer/vehicle/route panels,
# editing tools). Built from issue 5 on; for now this only checks that the Qt6 modules the app
# needs are installed, so a missing package shows up at configure time.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent Svg Positioning LinguistTools Test)
message(STATUS "Qt6 ${Qt6_VERSION} found (widgets library comes with the desktop app)")
