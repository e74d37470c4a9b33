// Start and goal poses: a press-drag with the goal tool sets the position at the press and the
// bearing towards the release; a plain click keeps the bearing; numeric editing; undo.

#include <QAction>
#include <QDoubleSpinBox>
#include <QTest>
#include <QUndoStack>

#include "gui/route_dock.hpp"
#include "gui/scene_geo.hpp"
#include "gui/scene_overlay.hpp"
#include "map/map_canvas.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

namespace {
double angleDiff(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 360.0);
    return std::min(d, 360.0 - d);
}
}  // namespace

class TestPoses : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { isolateSettings(); }

    void goalPressDragSetsBearing() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        const auto* frame = s.frame();
        w->setTool(gui::ToolKind::goal);
        const QPointF at(700, 500);
        // Drag towards the east of the raster (the demo raster is north-up: +x = east).
        drag(*w, at, at + QPointF(120, 0));
        const auto& g = s.pose(gui::PoseRole::goal);
        QVERIFY(g.has_value());
        QVERIFY(g->bearing_deg.has_value());
        // Independent expectation: bearing between the two points' lon/lat on the ground.
        const auto a = frame->pixel_to_wgs84(at.x(), at.y());
        const auto b = frame->pixel_to_wgs84(at.x() + 120, at.y());
        const double lat = a->y * M_PI / 180.0;
        const double expected =
            std::atan2((b->x - a->x) * std::cos(lat), b->y - a->y) * 180.0 / M_PI;
        QVERIFY2(angleDiff(*g->bearing_deg, expected) < 0.5,
                 qPrintable(QString("bearing %1, expected %2").arg(*g->bearing_deg).arg(expected)));
        QVERIFY(angleDiff(*g->bearing_deg, 90.0) < 3.0);
        // Position is the press point, not the release point.
        const auto pos = frame->pixel_to_planning(at.x(), at.y());
        QVERIFY(std::hypot(g->position_m.x - pos->x, g->position_m.y - pos->y) <
                1.5 * w->canvas().metresPerScreenPixel());
        QVERIFY(w->overlay().poseItem(gui::PoseRole::goal) != nullptr);

        // Drag to the south-west.
        drag(*w, at, at + QPointF(-80, 80));
        QVERIFY(angleDiff(*s.pose(gui::PoseRole::goal)->bearing_deg, 225.0) < 3.0);
        // A click elsewhere moves it and keeps the bearing.
        const double kept = *s.pose(gui::PoseRole::goal)->bearing_deg;
        click(*w, at + QPointF(50, 50));
        QCOMPARE(*s.pose(gui::PoseRole::goal)->bearing_deg, kept);
        const auto moved = frame->pixel_to_planning(at.x() + 50, at.y() + 50);
        QVERIFY(std::hypot(s.pose(gui::PoseRole::goal)->position_m.x - moved->x,
                           s.pose(gui::PoseRole::goal)->position_m.y - moved->y) <
                1.5 * w->canvas().metresPerScreenPixel());
        // Each drag was one undo step: undo twice gives the east-facing goal back.
        w->action("actionUndo")->trigger();
        w->action("actionUndo")->trigger();
        QVERIFY(angleDiff(*s.pose(gui::PoseRole::goal)->bearing_deg, 90.0) < 3.0);
        // The start tool sets the start, drag north.
        w->setTool(gui::ToolKind::start);
        drag(*w, at, at + QPointF(0, -100));
        QVERIFY(angleDiff(*s.pose(gui::PoseRole::start)->bearing_deg, 0.0) < 3.0);
    }

    void numericPoseEditing() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        auto* lon = w->routeDock().findChild<QDoubleSpinBox*>("startLon");
        auto* lat = w->routeDock().findChild<QDoubleSpinBox*>("startLat");
        auto* brg = w->routeDock().findChild<QDoubleSpinBox*>("startBearing");
        QVERIFY(lon && lat && brg);
        // The spin boxes show the demo start.
        const auto ll = s.frame()->planning_to_wgs84(s.pose(gui::PoseRole::start)->position_m.x,
                                                     s.pose(gui::PoseRole::start)->position_m.y);
        QVERIFY(std::abs(lon->value() - ll->x) < 1e-6);
        QVERIFY(std::abs(lat->value() - ll->y) < 1e-6);
        const int steps = s.undoStack()->count();
        // Type a new bearing with the keyboard and commit with Enter.
        brg->setFocus();
        brg->selectAll();
        QTest::keyClicks(brg, "45");
        QTest::keyClick(brg, Qt::Key_Return);
        QVERIFY(std::abs(*s.pose(gui::PoseRole::start)->bearing_deg - 45.0) < 1e-9);
        QCOMPARE(s.undoStack()->count(), steps + 1);
        // A new longitude moves the start.
        lon->setValue(ll->x + 0.0005);
        const auto ll2 = s.frame()->planning_to_wgs84(s.pose(gui::PoseRole::start)->position_m.x,
                                                      s.pose(gui::PoseRole::start)->position_m.y);
        QVERIFY(std::abs(ll2->x - (ll->x + 0.0005)) < 1e-7);
        QVERIFY(std::abs(ll2->y - ll->y) < 1e-7);
        // Undo restores the position, and the editor follows.
        w->action("actionUndo")->trigger();
        QVERIFY(std::abs(lon->value() - ll->x) < 1e-6);
    }
};

QTEST_MAIN(TestPoses)
#include "test_poses.moc"
