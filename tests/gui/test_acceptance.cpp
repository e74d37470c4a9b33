// The acceptance walk on ../shared/data/swellendam (skipped when absent), as a user does
// it: open the orthophoto with its layers, drop start and goal with headings (press-drag), plan
// with F5, draw a keep-out polygon across a trail the route uses, re-plan and see the route avoid
// it, undo and re-plan (the route uses the trail again), redo, export GeoJSON and GPX and read
// them back with OGR.

#include <memory>

#include <QAction>
#include <QDir>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include "gui/scene_overlay.hpp"
#include "map/map_canvas.hpp"
#include "offroad/map/map_builder.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

namespace {
struct DsCloser {
    void operator()(GDALDataset* d) const { GDALClose(d); }
};

/// Keyboard shortcut when the window is active, else the action (offscreen windows are not
/// always activated).
void shortcut(gui::MainWindow& w, const QString& action, QKeySequence keys) {
    if (QApplication::activeWindow() == &w) QTest::keySequence(&w, keys);
    else w.action(action)->trigger();
}

bool planWithF5(gui::MainWindow& w) {
    shortcut(w, "actionPlan", QKeySequence(Qt::Key_F5));
    return w.session().waitIdle(300000) && w.session().lastOutcome().has_value();
}
}  // namespace

class TestAcceptance : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateSettings();
        GDALAllRegister();
    }

    void swellendamWalkthrough() {
        const QDir data(QStringLiteral(OFFROAD_SHARED_DATA_DIR) + "/swellendam");
        if (!data.exists("ortho_3420B_wgs84.tif")) QSKIP("../shared/data/swellendam not present");
        gui::MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        if (!QTest::qWaitForWindowActive(&w, 2000)) qInfo("window not active: actions are triggered directly");
        auto settings = w.session().settings();
        settings.cell_size_m = 0.5;
        w.session().setSettings(settings);
        QStringList files{data.absoluteFilePath("ortho_3420B_wgs84.tif")};
        for (const char* f : {"trails", "roads", "buildings", "water", "rivers", "protected_areas"})
            files << data.absoluteFilePath(QString(f) + ".geojson");
        w.openFiles(files);  // as File > Open Map plus Add Layer, or one drop of all files
        QVERIFY(waitFor([&] { return w.session().hasMap() && w.session().waitIdle(10); }, 300000));
        auto& s = w.session();
        QCOMPARE(s.layers().size(), qsizetype(6));
        qInfo("map %d x %d cells of %.2f m", s.frame()->grid().width, s.frame()->grid().height,
              s.frame()->grid().cell_size_m);

        // Start and goal at the two ends of the longest trail line of the map (so the route has
        // a trail to follow), placed with the pose tools, press-drag for the headings.
        const auto& g = s.frame()->grid();
        const auto& m = s.builder()->map();
        auto free_at = [&](geo::XY gp) {
            const int c = int(gp.x), r = int(gp.y);
            return m.contains(c, r) && map::is_traversable(m.at(c, r));
        };
        std::optional<std::pair<geo::XY, geo::XY>> ends;
        double best = 0.0;
        for (const auto& f : s.builder()->features()) {
            if (f.cls != map::FeatureClass::trail) continue;
            for (const auto& line : f.lines) {
                if (line.size() < 10) continue;
                const geo::XY p = line[line.size() / 10], q = line[line.size() * 9 / 10];
                const double d = std::hypot(p.x - q.x, p.y - q.y) * g.cell_size_m;
                if (d > best && d < 1500.0 && free_at(p) && free_at(q)) {
                    best = d;
                    ends = {p, q};
                }
            }
        }
        QVERIFY(ends);
        const auto pa = g.grid_to_planning(ends->first.x, ends->first.y);
        const auto pb = g.grid_to_planning(ends->second.x, ends->second.y);
        qInfo("start and goal on one trail, %.0f m apart", best);
        const std::optional<QPointF> a = sceneOf(w, pa), b = sceneOf(w, pb);
        w.canvas().fitToMap();
        shortcut(w, "actionToolStart", QKeySequence(Qt::Key_S));
        QCOMPARE(w.toolKind(), gui::ToolKind::start);
        drag(w, *a, *a + QPointF(40, 30));  // towards the south-east
        shortcut(w, "actionToolGoal", QKeySequence(Qt::Key_G));
        drag(w, *b, *b + QPointF(0, -40));  // north
        QVERIFY(s.pose(gui::PoseRole::start) && s.pose(gui::PoseRole::start)->bearing_deg);
        QVERIFY(s.pose(gui::PoseRole::goal) && s.pose(gui::PoseRole::goal)->bearing_deg);

        QVERIFY(planWithF5(w));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        const route::Route first = s.lastOutcome()->result.route;
        qInfo("first route %.1f m, %zu segments", first.length_m(), first.segments.size());
        for (const auto& seg : first.segments)
            qInfo("  %s %.1f m", std::string(route::to_string(seg.kind)).c_str(), seg.length_m());

        // A route point on a trail cell (a trail the route follows or crosses), away from the
        // ends, with room to go round; else any such point on open ground.
        const auto* builder = s.builder();
        const auto& grid = builder->frame().grid();
        const double half = 10.0;
        auto cls = [&](geo::XY p) {
            const auto g = grid.planning_to_grid(p.x, p.y);
            const int c = int(g.x), r = int(g.y);
            return builder->map().contains(c, r) ? builder->map().at(c, r) : map::CellClass::outside;
        };
        auto roomy = [&](geo::XY p) {
            for (double dy = -half - 3; dy <= half + 3; dy += 1.0)
                for (double dx = -half - 3; dx <= half + 3; dx += 1.0)
                    if (!map::is_traversable(cls({p.x + dx, p.y + dy}))) return false;
            return true;
        };
        std::optional<geo::XY> target, fallback;
        const auto pts = densify(first, 2.0);
        double along = 0.0;
        for (std::size_t i = 1; i < pts.size() && !target; ++i) {
            along += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
            if (along < 150 || first.length_m() - along < 150) continue;
            if (!roomy(pts[i])) continue;
            if (cls(pts[i]) == map::CellClass::trail) target = pts[i];
            else if (!fallback) fallback = pts[i];
        }
        qInfo("keep-out square %s", target ? "across a trail the route uses" : "on open ground (no roomy trail cell on the route)");
        if (!target) target = fallback;
        QVERIFY2(target, "no open ground along the route");
        const geo::Ring square = {{target->x - half, target->y - half}, {target->x + half, target->y - half},
                                  {target->x + half, target->y + half}, {target->x - half, target->y + half}};
        QVERIFY(pointsInside(first, square) > 0);

        // Draw it: zoom in, keep-out tool (K), click four corners, Enter.
        w.canvas().centreOn(sceneOf(w, *target));
        w.canvas().zoomBy(8.0, QPointF(w.canvas().viewport()->rect().center()));
        shortcut(w, "actionToolKeepOut", QKeySequence(Qt::Key_K));
        for (const auto& p : square) click(w, sceneOf(w, p));
        QTest::keyClick(&w.canvas(), Qt::Key_Return);
        QCOMPARE(s.areas().size(), std::size_t{1});
        const geo::Ring drawn = s.areas().begin()->second.ring_m;

        QVERIFY(planWithF5(w));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        QCOMPARE(pointsInside(s.lastOutcome()->result.route, drawn), 0);
        qInfo("avoiding route %.1f m", s.lastOutcome()->result.route.length_m());

        // Undo (Ctrl+Z) and re-plan: back through the square.
        shortcut(w, "actionUndo", QKeySequence::Undo);
        QCOMPARE(s.areas().size(), std::size_t{0});
        QVERIFY(planWithF5(w));
        QVERIFY(s.lastOutcome()->result.ok());
        QVERIFY(pointsInside(s.lastOutcome()->result.route, square) > 0);

        // Redo, re-plan, export.
        shortcut(w, "actionRedo", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
        QCOMPARE(s.areas().size(), std::size_t{1});
        QVERIFY(planWithF5(w));
        QVERIFY(s.lastOutcome()->result.ok());
        QTemporaryDir tmp;
        QVERIFY(w.exportRoute(tmp.filePath("route.geojson"), false));
        QVERIFY(w.exportRoute(tmp.filePath("route.gpx"), true));
        for (const QString& name : {QString("route.geojson"), QString("route.gpx")}) {
            std::unique_ptr<GDALDataset, DsCloser> ds(static_cast<GDALDataset*>(
                GDALOpenEx(tmp.filePath(name).toUtf8().constData(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr)));
            QVERIFY2(ds, qPrintable(name));
            OGRLayer* layer = name.endsWith("gpx") ? ds->GetLayerByName("tracks") : ds->GetLayer(0);
            QVERIFY(layer && layer->GetFeatureCount() >= 1);
            // No exported vertex inside the keep-out polygon.
            int vertices = 0, in = 0;
            for (std::unique_ptr<OGRFeature> f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
                OGRGeometry* g = f->GetGeometryRef();
                std::vector<const OGRLineString*> lines;
                if (wkbFlatten(g->getGeometryType()) == wkbLineString) lines.push_back(g->toLineString());
                else if (wkbFlatten(g->getGeometryType()) == wkbMultiLineString)
                    for (const auto* l : g->toMultiLineString()) lines.push_back(l);
                for (const auto* l : lines)
                    for (int i = 0; i < l->getNumPoints(); ++i) {
                        const auto p = s.frame()->wgs84_to_planning(l->getX(i), l->getY(i));
                        ++vertices;
                        in += p && inside(drawn, *p);
                    }
            }
            QVERIFY(vertices > 10);
            QCOMPARE(in, 0);
        }
    }
};

QTEST_MAIN(TestAcceptance)
#include "test_acceptance.moc"
