#pragma once
// Shared helpers of the desktop app's Qt Tests: isolated settings, opening the demo map in a
// MainWindow, simulated mouse/wheel input on the canvas at scene points, answering the File
// menu's dialogs by typing into them, window screenshots, and route geometry checks.

#include <functional>
#include <memory>
#include <vector>

#include <QPointF>
#include <QString>
#include <QTest>

#include "gui/main_window.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/route/route.hpp"

namespace offroad::guitest {

/// Test-mode standard paths, a test organisation name and empty settings.
void isolateSettings();
/// Processes events until pred() holds or timeout_ms passes; returns pred().
bool waitFor(const std::function<bool()>& pred, int timeout_ms);
/// A shown MainWindow with the demo map (and its poses and keep-out area) loaded; nullptr (and
/// a QWARN) when the demo map file is absent; nullptr after recording a test failure when the
/// demo exists but does not load (or does not settle) within 60 s. Use OFFROAD_OPEN_DEMO_WINDOW.
std::unique_ptr<gui::MainWindow> openDemoWindow();

/// In a test slot: `auto w` = the demo window; the slot skips when the demo map was not built
/// and stops (failed) when it exists but does not load.
#define OFFROAD_OPEN_DEMO_WINDOW(w)                 \
    auto w = ::offroad::guitest::openDemoWindow();  \
    if (!(w) && QTest::currentTestFailed()) return; \
    if (!(w)) QSKIP("demo map not built")

// Mouse input on the canvas's viewport at scene (raster pixel) positions.
void press(gui::MainWindow& w, QPointF scene, Qt::MouseButton b = Qt::LeftButton);
void move(gui::MainWindow& w, QPointF scene, Qt::MouseButtons held = Qt::LeftButton);
void release(gui::MainWindow& w, QPointF scene, Qt::MouseButton b = Qt::LeftButton);
void click(gui::MainWindow& w, QPointF scene);
/// press, release, double-click, release (what a real double click delivers).
void doubleClick(gui::MainWindow& w, QPointF scene);
/// A press, moves in steps, release.
void drag(gui::MainWindow& w, QPointF from, QPointF to, int steps = 8);

/// Mouse wheel over the canvas at a scene point: steps notches (positive zooms in).
void wheel(gui::MainWindow& w, QPointF scene, int steps);
/// Screen (viewport) position of a scene point.
QPoint viewPos(gui::MainWindow& w, QPointF scene);

/// Arms an answer for the next modal QFileDialog: once it is shown, types dir (if not empty) and
/// Enter to go there, then replaces the file name text with `names` (one name, or several as
/// "a" "b") and presses Enter, as a user would. The returned flag turns true when it answered.
std::shared_ptr<bool> answerFileDialog(const QString& dir, const QString& names,
                                       int timeout_ms = 10000);

/// Saves the window's image to $OFFROAD_SCREENSHOT_DIR (else <tmp>/offroad-gui-screenshots) as
/// name.png; returns the path (empty on failure).
QString screenshot(QWidget& w, const QString& name);

QPointF sceneOf(gui::MainWindow& w, geo::XY planning_m);

/// Point-in-polygon (even-odd) in planning metres.
bool inside(const geo::Ring& ring, geo::XY p);
/// Route points every step_m along every segment.
std::vector<geo::XY> densify(const route::Route& route, double step_m = 0.25);
/// Number of densified route points inside the ring.
int pointsInside(const route::Route& route, const geo::Ring& ring);

}  // namespace offroad::guitest
