#pragma once
// Shared helpers of the desktop app's Qt Tests: isolated settings, opening the demo map in a
// MainWindow, simulated mouse input on the canvas at scene points, and route geometry checks.

#include <functional>
#include <memory>
#include <vector>

#include <QPointF>
#include <QString>

#include "gui/main_window.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/route/route.hpp"

namespace offroad::guitest {

/// Test-mode standard paths, a test organisation name and empty settings.
void isolateSettings();
/// Processes events until pred() holds or timeout_ms passes; returns pred().
bool waitFor(const std::function<bool()>& pred, int timeout_ms);
/// A shown MainWindow with the demo map (and its poses and keep-out area) loaded; nullptr (and
/// a QWARN) when the demo map is missing.
std::unique_ptr<gui::MainWindow> openDemoWindow();

// Mouse input on the canvas's viewport at scene (raster pixel) positions.
void press(gui::MainWindow& w, QPointF scene, Qt::MouseButton b = Qt::LeftButton);
void move(gui::MainWindow& w, QPointF scene, Qt::MouseButtons held = Qt::LeftButton);
void release(gui::MainWindow& w, QPointF scene, Qt::MouseButton b = Qt::LeftButton);
void click(gui::MainWindow& w, QPointF scene);
/// press, release, double-click, release (what a real double click delivers).
void doubleClick(gui::MainWindow& w, QPointF scene);
/// A press, moves in steps, release.
void drag(gui::MainWindow& w, QPointF from, QPointF to, int steps = 8);

QPointF sceneOf(gui::MainWindow& w, geo::XY planning_m);

/// Point-in-polygon (even-odd) in planning metres.
bool inside(const geo::Ring& ring, geo::XY p);
/// Route points every step_m along every segment.
std::vector<geo::XY> densify(const route::Route& route, double step_m = 0.25);
/// Number of densified route points inside the ring.
int pointsInside(const route::Route& route, const geo::Ring& ring);

}  // namespace offroad::guitest
