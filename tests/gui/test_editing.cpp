// Editing on the demo map with simulated mouse and key input: a keep-out polygon drawn across
// the route makes the re-planned route avoid it; undo and redo; Esc/Backspace/Enter rules of the
// polygon tool; vertex editing with the select tool; the class overlay's copy of the map after a
// load (made on the worker), a reload and area edits; the status bar's cell class is not read
// while a job applies area edits.

#include <atomic>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include <QAction>
#include <QSemaphore>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include "gui/scene_overlay.hpp"
#include "map/class_overlay.hpp"
#include "map/map_canvas.hpp"
#include "offroad/map/map_builder.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

namespace {

/// A route point at least min_from_ends_m from both ends whose square of half-side r_m (plus 3 m)
/// holds only ground a vehicle can cross or trees (so a keep-out square there leaves a detour).
std::optional<geo::XY> openGroundOnRoute(const gui::Session& s, const route::Route& r, double r_m,
                                         double min_from_ends_m) {
    const auto pts = densify(r, 2.0);
    const auto* b = s.builder();
    if (!b || pts.empty()) return std::nullopt;
    const auto& grid = b->frame().grid();
    const auto& m = b->map();
    const double total = r.length_m();
    double along = 0.0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
        along += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
        if (along < min_from_ends_m || total - along < min_from_ends_m) continue;
        bool free = true;
        for (double dy = -r_m - 3; dy <= r_m + 3 && free; dy += grid.cell_size_m)
            for (double dx = -r_m - 3; dx <= r_m + 3 && free; dx += grid.cell_size_m) {
                const auto g = grid.planning_to_grid(pts[i].x + dx, pts[i].y + dy);
                const int c = int(std::floor(g.x)), rr = int(std::floor(g.y));
                // trees may be inside (they are blocked anyway); no water, building or keep-out
                free = m.contains(c, rr) &&
                       (map::is_traversable(m.at(c, rr)) || m.at(c, rr) == map::CellClass::tree);
            }
        if (free) return pts[i];
    }
    return std::nullopt;
}

std::uint8_t overlayCell(gui::MainWindow& w, int col, int row) {
    const auto* item =
        dynamic_cast<const mapview::ClassOverlayItem*>(w.canvas().classOverlayItem());
    return item ? item->cellAt(col, row) : std::uint8_t{255};
}

/// Number of cells where the class overlay's copy differs from the builder's map (-1: no overlay
/// or a different size).
long long overlayMismatches(gui::MainWindow& w) {
    const auto* item =
        dynamic_cast<const mapview::ClassOverlayItem*>(w.canvas().classOverlayItem());
    const auto& m = w.session().builder()->map();
    if (!item || item->gridWidth() != m.width() || item->gridHeight() != m.height()) return -1;
    long long bad = 0;
    for (int r = 0; r < m.height(); ++r)
        for (int c = 0; c < m.width(); ++c) bad += item->cellAt(c, r) != std::uint8_t(m.at(c, r));
    return bad;
}

bool planAndWait(gui::MainWindow& w) {
    w.action("actionPlan")->trigger();
    return w.session().waitIdle(60000) && w.session().lastOutcome().has_value();
}

}  // namespace

class TestEditing : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { isolateSettings(); }

    void classOverlayTakesTheWorkersCopyOfTheMap() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        QVERIFY(s.waitIdle(30000));
        // The cells copied on the worker were handed to the overlay (nothing left to take), and
        // they are the builder's map cell for cell, including the demo's keep-out area.
        QVERIFY(s.takeCellSnapshot().empty());
        QCOMPARE(overlayMismatches(*w), 0LL);
        // A reload of the same raster (the layers again) swaps in a new map, frees the old one
        // on the worker, and the overlay follows it; the window keeps working.
        const auto layers = s.layers();
        QSignalSpy loaded(&s, &gui::Session::mapLoaded);
        s.setLayers(layers);
        QVERIFY(waitFor([&] { return loaded.count() == 1 && s.waitIdle(10); }, 60000));
        QVERIFY(s.takeCellSnapshot().empty());
        QCOMPARE(overlayMismatches(*w), 0LL);
        QVERIFY(planAndWait(*w));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
    }

    void keepOutPolygonIsAvoidedAndUndoable() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        QVERIFY(s.pose(gui::PoseRole::start) && s.pose(gui::PoseRole::goal));
        QVERIFY(planAndWait(*w));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        const route::Route before = s.lastOutcome()->result.route;

        const double half = 8.0;
        const auto centre = openGroundOnRoute(s, before, half, 60.0);
        QVERIFY2(centre, "no open ground on the demo route to block");
        const geo::Ring square = {{centre->x - half, centre->y - half},
                                  {centre->x + half, centre->y - half},
                                  {centre->x + half, centre->y + half},
                                  {centre->x - half, centre->y + half}};
        QVERIFY(pointsInside(before, square) > 0);
        const auto& g0 = s.builder()->frame().grid();
        const auto c0 = g0.planning_to_grid(centre->x, centre->y);
        const map::CellClass centre_class = s.builder()->map().at(int(c0.x), int(c0.y));

        // Draw it with the keep-out tool: zoom so the square is big on screen, click 3 corners,
        // double-click the 4th.
        w->canvas().centreOn(sceneOf(*w, *centre));
        w->canvas().zoomBy(4.0, QPointF(w->canvas().viewport()->rect().center()));
        w->setTool(gui::ToolKind::keep_out);
        const std::size_t areas_before = s.areas().size();
        QSignalSpy cells(&s, &gui::Session::mapCellsChanged);
        click(*w, sceneOf(*w, square[0]));
        click(*w, sceneOf(*w, square[1]));
        click(*w, sceneOf(*w, square[2]));
        QCOMPARE(w->polygonTool(map::FeatureClass::restricted).vertexCount(), 3);
        doubleClick(*w, sceneOf(*w, square[3]));
        QCOMPARE(w->polygonTool(map::FeatureClass::restricted).vertexCount(), 0);
        QCOMPARE(s.areas().size(), areas_before + 1);
        const auto& drawn = s.areas().rbegin()->second;
        QCOMPARE(drawn.kind, map::FeatureClass::restricted);
        QCOMPARE(drawn.ring_m.size(), std::size_t{4});
        for (std::size_t i = 0; i < 4; ++i) {
            QVERIFY(std::abs(drawn.ring_m[i].x - square[i].x) < 0.5);
            QVERIFY(std::abs(drawn.ring_m[i].y - square[i].y) < 0.5);
        }
        QVERIFY(s.waitIdle(30000));
        // The intermediate map was updated incrementally: the centre cell is restricted now, and
        // only a window around the polygon was recomputed.
        QVERIFY(cells.count() >= 1);
        const auto win = cells.last().at(0).value<map::CellWindow>();
        const auto& grid = s.builder()->frame().grid();
        QVERIFY(!win.empty());
        QVERIFY(double(win.c1 - win.c0) * (win.r1 - win.r0) < 0.25 * grid.width * grid.height);
        const auto gc = grid.planning_to_grid(centre->x, centre->y);
        QCOMPARE(s.builder()->map().at(int(gc.x), int(gc.y)), map::CellClass::restricted);
        // ... and the class overlay's copy of that window with it.
        QCOMPARE(overlayCell(*w, int(gc.x), int(gc.y)), std::uint8_t(map::CellClass::restricted));
        QVERIFY(s.resultStale());

        // Re-plan: the route avoids the polygon.
        QVERIFY(planAndWait(*w));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        const route::Route avoiding = s.lastOutcome()->result.route;
        QCOMPARE(pointsInside(avoiding, drawn.ring_m), 0);
        QVERIFY(w->overlay().routeItem(route::SegmentKind::offroad) != nullptr ||
                w->overlay().routeItem(route::SegmentKind::trail) != nullptr);

        // Undo removes it; the re-planned route goes through the square again.
        w->action("actionUndo")->trigger();
        QCOMPARE(s.areas().size(), areas_before);
        QVERIFY(planAndWait(*w));
        QVERIFY(s.lastOutcome()->result.ok());
        QCOMPARE(s.builder()->map().at(int(gc.x), int(gc.y)), centre_class);
        QCOMPARE(overlayCell(*w, int(gc.x), int(gc.y)), std::uint8_t(centre_class));
        QVERIFY(pointsInside(s.lastOutcome()->result.route, square) > 0);

        // Redo brings it back; the route avoids it again.
        w->action("actionRedo")->trigger();
        QCOMPARE(s.areas().size(), areas_before + 1);
        QVERIFY(planAndWait(*w));
        QVERIFY(s.lastOutcome()->result.ok());
        QCOMPARE(pointsInside(s.lastOutcome()->result.route, s.areas().rbegin()->second.ring_m), 0);
    }

    void polygonToolKeys() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        int asked = 0;
        bool answer = false;
        w->setConfirm([&](const QString&) {
            ++asked;
            return answer;
        });
        auto& s = w->session();
        const std::size_t n0 = s.areas().size();
        w->setTool(gui::ToolKind::passable);
        auto& tool = w->polygonTool(map::FeatureClass::passable);
        const QPointF c(800, 600);
        click(*w, c);
        click(*w, c + QPointF(60, 0));
        // Esc with 2 vertices cancels without asking.
        QTest::keyClick(&w->canvas(), Qt::Key_Escape);
        QCOMPARE(tool.vertexCount(), 0);
        QCOMPARE(asked, 0);
        // 3 vertices: Esc asks; "no" keeps the polygon.
        click(*w, c);
        click(*w, c + QPointF(60, 0));
        click(*w, c + QPointF(60, 60));
        QTest::keyClick(&w->canvas(), Qt::Key_Escape);
        QCOMPARE(asked, 1);
        QCOMPARE(tool.vertexCount(), 3);
        // The half-drawn polygon survives a tool switch.
        w->setTool(gui::ToolKind::navigate);
        w->setTool(gui::ToolKind::passable);
        QCOMPARE(tool.vertexCount(), 3);
        // Backspace removes the last vertex; Enter with 2 does not close.
        QTest::keyClick(&w->canvas(), Qt::Key_Backspace);
        QCOMPARE(tool.vertexCount(), 2);
        QTest::keyClick(&w->canvas(), Qt::Key_Return);
        QCOMPARE(tool.vertexCount(), 2);
        QCOMPARE(s.areas().size(), n0);
        // A concave shape, closed with Enter.
        click(*w, c + QPointF(30, 20));
        click(*w, c + QPointF(0, 60));
        QTest::keyClick(&w->canvas(), Qt::Key_Return);
        QCOMPARE(tool.vertexCount(), 0);
        QCOMPARE(s.areas().size(), n0 + 1);
        QCOMPARE(s.areas().rbegin()->second.kind, map::FeatureClass::passable);
        QCOMPARE(s.areas().rbegin()->second.ring_m.size(), std::size_t{4});
        // 3 vertices, Esc, "yes": dropped.
        answer = true;
        click(*w, c);
        click(*w, c + QPointF(60, 0));
        click(*w, c + QPointF(60, 60));
        QTest::keyClick(&w->canvas(), Qt::Key_Escape);
        QCOMPARE(asked, 2);
        QCOMPARE(tool.vertexCount(), 0);
        QCOMPARE(s.areas().size(), n0 + 1);
        QCOMPARE(s.undoStack()->count() >= 1, true);
    }

    void vertexEditing() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        w->setTool(gui::ToolKind::keep_out);
        const QPointF c(900, 300);
        const QPolygonF square{c, c + QPointF(80, 0), c + QPointF(80, 80), c + QPointF(0, 80)};
        for (int i = 0; i < 3; ++i) click(*w, square[i]);
        doubleClick(*w, square[3]);
        const gui::AreaId id = s.areas().rbegin()->first;
        const geo::Ring original = s.areas().at(id).ring_m;
        QCOMPARE(original.size(), std::size_t{4});
        const int undo_count = s.undoStack()->count();

        w->setTool(gui::ToolKind::select);
        click(*w, c + QPointF(40, 40));  // inside: selects
        QCOMPARE(w->overlay().selectedArea().value_or(-1), id);
        // Drag vertex 2 outwards: one undo step, only that vertex moves.
        drag(*w, square[2], square[2] + QPointF(30, 20));
        QCOMPARE(s.undoStack()->count(), undo_count + 1);
        const geo::Ring moved = s.areas().at(id).ring_m;
        QCOMPARE(moved.size(), std::size_t{4});
        QCOMPARE(moved[0].x, original[0].x);
        QCOMPARE(moved[1].y, original[1].y);
        const auto want = toPlanningOrDie(*w, square[2] + QPointF(30, 20));
        // within the rounding of the event to whole screen pixels
        QVERIFY(std::hypot(moved[2].x - want.x, moved[2].y - want.y) <
                1.5 * w->canvas().metresPerScreenPixel());
        // Insert a vertex from the mid-edge handle of edge 0-1 and drag it.
        const QPointF mid = (square[0] + square[1]) / 2.0;
        drag(*w, mid, mid + QPointF(0, -25));
        QCOMPARE(s.areas().at(id).ring_m.size(), std::size_t{5});
        QCOMPARE(s.undoStack()->count(), undo_count + 2);
        // Delete the selected (inserted) vertex, then the whole polygon.
        QTest::keyClick(&w->canvas(), Qt::Key_Delete);
        QCOMPARE(s.areas().at(id).ring_m.size(), std::size_t{4});
        w->overlay().select(id);
        QTest::keyClick(&w->canvas(), Qt::Key_Delete);
        QVERIFY(!s.areas().count(id));
        // Undo all three edits back to the moved square, then to the original.
        w->action("actionUndo")->trigger();
        QVERIFY(s.areas().count(id));
        w->action("actionUndo")->trigger();
        QCOMPARE(s.areas().at(id).ring_m.size(), std::size_t{5});
        w->action("actionUndo")->trigger();
        w->action("actionUndo")->trigger();
        const geo::Ring back = s.areas().at(id).ring_m;
        QCOMPARE(back.size(), std::size_t{4});
        QCOMPARE(back[2].x, original[2].x);
        QCOMPARE(back[2].y, original[2].y);
        QVERIFY(s.waitIdle(30000));
    }

    // Session::cellClassAt reads the map from the GUI thread only when no job can write it: not
    // while a job (here one that applies an area edit and then plans) is applying its edits,
    // but again during its plan, which only reads the map, and after it.
    void cellClassWaitsForAreaEditsOfAPlanningJob() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        QVERIFY(s.pose(gui::PoseRole::start).has_value());
        const auto p = freeGroundNear(s, s.pose(gui::PoseRole::start)->position_m, 4.0);
        QVERIFY2(p, "no open ground near the demo start");
        QVERIFY(s.cellClassAt(*p) == std::optional<map::CellClass>(map::CellClass::free));

        // The worker waits in the hooks until the test lets it go (or 30 s pass: no hang on
        // failure); the guard lets it go whatever happens.
        QSemaphore in_edit, go_edit, in_plan, go_plan;
        std::atomic<bool> first_stage{true};
        s.setWorkerEditHook([&] {
            in_edit.release();
            (void)go_edit.tryAcquire(1, 30000);
        });
        s.setWorkerStageHook([&](std::string_view) {
            if (!first_stage.exchange(false)) return;
            in_plan.release();
            (void)go_plan.tryAcquire(1, 30000);
        });
        struct Release {
            QSemaphore& a;
            QSemaphore& b;
            gui::Session& s;
            ~Release() {
                a.release();
                b.release();
                s.waitIdle(60000);
                s.setWorkerEditHook({});
                s.setWorkerStageHook({});
            }
        } release{go_edit, go_plan, s};

        // Auto re-plan: the edit and the plan run as one job.
        s.setAutoReplan(true);
        const double h = 4.0;
        s.insertArea(s.newAreaId(), gui::UserArea{map::FeatureClass::restricted,
                                                  {{p->x - h, p->y - h},
                                                   {p->x + h, p->y - h},
                                                   {p->x + h, p->y + h},
                                                   {p->x - h, p->y + h}}});
        QVERIFY(in_edit.tryAcquire(1, 30000));
        QVERIFY(s.planning());        // the job plans once its edit is applied
        QVERIFY(!s.cellClassAt(*p));  // meanwhile the worker may be writing the cells
        go_edit.release();
        QVERIFY(in_plan.tryAcquire(1, 60000));
        QVERIFY(s.planning());
        QVERIFY(s.cellClassAt(*p) == std::optional<map::CellClass>(map::CellClass::restricted));
        go_plan.release();
        QVERIFY(s.waitIdle(60000));
        QVERIFY(s.cellClassAt(*p) == std::optional<map::CellClass>(map::CellClass::restricted));
        s.setAutoReplan(false);
    }

  private:
    /// A point within 200 m of `from` whose square of half-side r_m is all free cells.
    static std::optional<geo::XY> freeGroundNear(const gui::Session& s, geo::XY from, double r_m) {
        const auto* b = s.builder();
        if (!b) return std::nullopt;
        const auto& grid = b->frame().grid();
        const auto& m = b->map();
        for (double d = 10.0; d < 200.0; d += 5.0)
            for (int k = 0; k < 16; ++k) {
                const double a = k * std::numbers::pi / 8.0;
                const geo::XY q{from.x + d * std::cos(a), from.y + d * std::sin(a)};
                bool free = true;
                for (double dy = -r_m - 2; dy <= r_m + 2 && free; dy += grid.cell_size_m)
                    for (double dx = -r_m - 2; dx <= r_m + 2 && free; dx += grid.cell_size_m) {
                        const auto g = grid.planning_to_grid(q.x + dx, q.y + dy);
                        const int c = int(std::floor(g.x)), r = int(std::floor(g.y));
                        free = m.contains(c, r) && m.at(c, r) == map::CellClass::free;
                    }
                if (free) return q;
            }
        return std::nullopt;
    }

    static geo::XY toPlanningOrDie(gui::MainWindow& w, QPointF scene) {
        const auto p = w.session().frame()->pixel_to_planning(scene.x(), scene.y());
        return p ? *p : geo::XY{};
    }
};

QTEST_MAIN(TestEditing)
#include "test_editing.moc"
