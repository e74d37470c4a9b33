// The issue's acceptance walk on ../shared/data/swellendam (skipped when absent), as a new user
// does it, with input events only: File ▸ Open Map (Ctrl+O) and Add Layer (the File menu by
// mouse) through the real file dialogs, start and goal placed with the S/G tools by press-drag,
// plan with F5 and the Route dock's Plan button, a keep-out polygon drawn with K and clicks across
// a trail the route uses, re-plan (the route avoids it), undo (Ctrl+Z) and re-plan (back through
// it), redo, export GeoJSON (Ctrl+E) and GPX (Ctrl+Shift+E) through the save dialogs, read back
// with OGR. The test reads the window's state only to check and to know where things are on the
// map; screenshots of the key steps go to $OFFROAD_SCREENSHOT_DIR (default <tmp>/offroad-gui-screenshots).

#include <memory>

#include <QAction>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include "gui/layers_dock.hpp"
#include "gui/route_dock.hpp"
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

/// Keys to the window's focus widget, as the keyboard delivers them (shortcuts included).
void keys(gui::MainWindow& w, const QKeySequence& k) {
    QWidget* target = QApplication::focusWidget() ? QApplication::focusWidget() : &w;
    QTest::keySequence(target, k);
}

bool waitPlanned(gui::MainWindow& w) {
    return w.session().waitIdle(120000) && w.session().lastOutcome().has_value();
}

/// Clicks a File-menu entry with the mouse: the menu bar title, then the entry.
bool clickMenu(gui::MainWindow& w, const QString& menu_title, const QString& entry_name) {
    QMenuBar* bar = w.menuBar();
    QAction* title = nullptr;
    for (QAction* a : bar->actions())
        if (a->text().remove('&') == menu_title) title = a;
    if (!title || !title->menu()) return false;
    QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(title).center());
    QMenu* menu = title->menu();
    if (!QTest::qWaitForWindowExposed(menu)) return false;
    QAction* entry = w.action(entry_name);
    if (!entry) return false;
    QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier, menu->actionGeometry(entry).center());
    return true;
}

/// Exports through the save dialog opened by the shortcut; checks the file reads back with OGR
/// and that no vertex lies inside the keep-out ring.
void exportAndReadBack(gui::MainWindow& w, const QKeySequence& k, const QString& path, const geo::Ring& keep_out) {
    auto answered = answerFileDialog({}, path);
    keys(w, k);
    QVERIFY(*answered);
    // The window gets the focus back when the dialog closes (also without a window manager).
    QVERIFY(QTest::qWaitForWindowActive(&w, 5000));
    QVERIFY2(QFileInfo::exists(path), qPrintable(w.lastError()));
    std::unique_ptr<GDALDataset, DsCloser> ds(static_cast<GDALDataset*>(
        GDALOpenEx(path.toUtf8().constData(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr)));
    QVERIFY2(ds, qPrintable(path));
    OGRLayer* layer = path.endsWith("gpx") ? ds->GetLayerByName("tracks") : ds->GetLayer(0);
    QVERIFY(layer && layer->GetFeatureCount() >= 1);
    int vertices = 0, in = 0;
    for (std::unique_ptr<OGRFeature> f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
        OGRGeometry* g = f->GetGeometryRef();
        std::vector<const OGRLineString*> lines;
        if (wkbFlatten(g->getGeometryType()) == wkbLineString) lines.push_back(g->toLineString());
        else if (wkbFlatten(g->getGeometryType()) == wkbMultiLineString)
            for (const auto* l : g->toMultiLineString()) lines.push_back(l);
        for (const auto* l : lines)
            for (int i = 0; i < l->getNumPoints(); ++i) {
                const auto p = w.session().frame()->wgs84_to_planning(l->getX(i), l->getY(i));
                ++vertices;
                in += p && inside(keep_out, *p);
            }
    }
    QVERIFY(vertices > 10);
    QCOMPARE(in, 0);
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
        if (!data.exists("ortho_3420B_wgs84.tif"))
            QSKIP(qPrintable("Swellendam data absent (" + data.absolutePath() + "): the acceptance walk needs ../shared/data"));
        gui::MainWindow w;  // default settings, as a new user has them
        w.resize(1920, 1080);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        QVERIFY2(QTest::qWaitForWindowActive(&w, 5000), "the window must be active for its keyboard shortcuts");
        w.canvas().setFocus();
        auto& s = w.session();

        // File ▸ Open Map with Ctrl+O: type the orthophoto's path into the dialog.
        auto answered = answerFileDialog({}, data.absoluteFilePath("ortho_3420B_wgs84.tif"));
        keys(w, QKeySequence::Open);
        QVERIFY(*answered);
        QVERIFY(QTest::qWaitForWindowActive(&w, 5000));
        QVERIFY(waitFor([&] { return s.hasMap() && s.waitIdle(10); }, 120000));
        // File ▸ Add Layer… with the mouse: go to the data directory, select the six layers.
        answered = answerFileDialog(data.absolutePath(),
                                    R"("trails.geojson" "roads.geojson" "buildings.geojson" "water.geojson" )"
                                    R"("rivers.geojson" "protected_areas.geojson")");
        QVERIFY(clickMenu(w, "File", "actionAddLayer"));
        QVERIFY(*answered);
        QVERIFY(QTest::qWaitForWindowActive(&w, 5000));
        QVERIFY(waitFor([&] { return !s.loading() && s.waitIdle(10); }, 120000));
        QVERIFY2(s.layers().size() == 6, qPrintable(QString("%1 layers loaded").arg(s.layers().size())));
        QVERIFY(waitFor([&] { return !w.canvas().tilesPending(); }, 30000));
        qInfo("map %d x %d cells of %.2f m (the raster's resolution)", s.frame()->grid().width,
              s.frame()->grid().height, s.frame()->grid().cell_size_m);
        // The Layers dock lists them; rivers.geojson (waterway=river, auto-classified as water)
        // has no feature on this raster, and says so instead of asking for a class.
        auto* table = w.layersDock().layerTable();
        QCOMPARE(table->rowCount(), 6);
        int flagged = 0;
        for (int r = 0; r < 6; ++r) {
            const QString tip = table->item(r, 0)->toolTip();
            if (tip.contains("rivers")) {
                QVERIFY2(tip.contains("is on the map"), qPrintable(tip));
                ++flagged;
            } else {
                QVERIFY2(table->item(r, 1)->text().toInt() > 0, qPrintable(tip));
            }
        }
        QCOMPARE(flagged, 1);
        screenshot(w, "acceptance-1-map-and-layers");

        // Start and goal near the two ends of the longest trail line (so the route has a trail to
        // follow), placed with S and G, press-drag for the headings.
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
        // Fit (Ctrl+0), then wheel-zoom about their midpoint until they are ~600 px apart.
        const QPointF mid = (sceneOf(w, pa) + sceneOf(w, pb)) / 2.0;
        auto frame_both = [&] {
            keys(w, QKeySequence(Qt::CTRL | Qt::Key_0));
            for (int i = 0; i < 12; ++i) {
                const QPointF d = viewPos(w, sceneOf(w, pa)) - viewPos(w, sceneOf(w, pb));
                if (std::hypot(d.x(), d.y()) * 1.25 > 600.0) break;
                wheel(w, mid, 1);
            }
        };
        frame_both();
        keys(w, QKeySequence(Qt::Key_S));
        QCOMPARE(w.toolKind(), gui::ToolKind::start);
        drag(w, sceneOf(w, pa), sceneOf(w, pa) + QPointF(40, 30) / w.canvas().transform().m11());  // south-east
        keys(w, QKeySequence(Qt::Key_G));
        QCOMPARE(w.toolKind(), gui::ToolKind::goal);
        drag(w, sceneOf(w, pb), sceneOf(w, pb) + QPointF(0, -40) / w.canvas().transform().m11());  // north
        QVERIFY(s.pose(gui::PoseRole::start) && s.pose(gui::PoseRole::start)->bearing_deg);
        QVERIFY(s.pose(gui::PoseRole::goal) && s.pose(gui::PoseRole::goal)->bearing_deg);
        QVERIFY(std::abs(*s.pose(gui::PoseRole::goal)->bearing_deg) < 1.0 ||
                std::abs(*s.pose(gui::PoseRole::goal)->bearing_deg - 360.0) < 1.0);

        // Plan with the Route dock's button.
        QTest::mouseClick(w.routeDock().planButton(), Qt::LeftButton);
        QVERIFY(waitPlanned(w));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        const route::Route first = s.lastOutcome()->result.route;
        qInfo("first route %.1f m, %zu segments", first.length_m(), first.segments.size());
        for (const auto& [kind, len] : first.length_by_kind_m())
            qInfo("  %s %.1f m", std::string(route::to_string(kind)).c_str(), len);
        for (const auto& [kind, len] : first.length_by_kind_m())
            if (len > 0) QVERIFY(w.overlay().routeItem(kind) != nullptr);
        QVERIFY(w.statusBar()->currentMessage().startsWith("Route planned"));
        screenshot(w, "acceptance-2-first-route");

        // A route point on a trail cell (a trail the route follows or crosses), away from the
        // ends, with room to go round; else any such point on open ground.
        const auto* builder = s.builder();
        const auto& grid = builder->frame().grid();
        const double half = 10.0;
        auto cls = [&](geo::XY p) {
            const auto gp = grid.planning_to_grid(p.x, p.y);
            const int c = int(gp.x), r = int(gp.y);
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

        // Draw it: wheel-zoom on it until the square is ~100 px, keep-out tool (K), click the four
        // corners, Enter.
        const QPointF at = sceneOf(w, *target);
        for (int i = 0; i < 20; ++i) {
            const QPointF d = viewPos(w, sceneOf(w, square[0])) - viewPos(w, sceneOf(w, square[2]));
            if (std::abs(d.x()) > 100.0) break;
            wheel(w, at, 1);
        }
        keys(w, QKeySequence(Qt::Key_K));
        QCOMPARE(w.toolKind(), gui::ToolKind::keep_out);
        for (const auto& p : square) click(w, sceneOf(w, p));
        QTest::keyClick(&w.canvas(), Qt::Key_Return);
        QCOMPARE(s.areas().size(), std::size_t{1});
        const geo::Ring drawn = s.areas().begin()->second.ring_m;
        QVERIFY(w.routeDock().statusText().contains("out of date"));
        screenshot(w, "acceptance-3-keep-out-drawn");

        keys(w, QKeySequence(Qt::Key_F5));
        QVERIFY(waitPlanned(w));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        QCOMPARE(pointsInside(s.lastOutcome()->result.route, drawn), 0);
        qInfo("avoiding route %.1f m", s.lastOutcome()->result.route.length_m());
        frame_both();
        screenshot(w, "acceptance-4-route-avoids-keep-out");

        // Undo (Ctrl+Z) and re-plan: back through the square.
        keys(w, QKeySequence::Undo);
        QCOMPARE(s.areas().size(), std::size_t{0});
        keys(w, QKeySequence(Qt::Key_F5));
        QVERIFY(waitPlanned(w));
        QVERIFY(s.lastOutcome()->result.ok());
        QVERIFY(pointsInside(s.lastOutcome()->result.route, square) > 0);
        screenshot(w, "acceptance-5-undone-replanned");

        // Redo (Ctrl+Shift+Z), re-plan, export through the save dialogs, read back with OGR.
        keys(w, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
        QCOMPARE(s.areas().size(), std::size_t{1});
        keys(w, QKeySequence(Qt::Key_F5));
        QVERIFY(waitPlanned(w));
        QVERIFY(s.lastOutcome()->result.ok());
        QCOMPARE(pointsInside(s.lastOutcome()->result.route, drawn), 0);
        QTemporaryDir tmp;
        exportAndReadBack(w, QKeySequence(Qt::CTRL | Qt::Key_E), tmp.filePath("route.geojson"), drawn);
        if (QTest::currentTestFailed()) return;
        exportAndReadBack(w, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), tmp.filePath("route.gpx"), drawn);
        if (QTest::currentTestFailed()) return;
        // The window kept the focus through the dialogs: the shortcuts still work.
        keys(w, QKeySequence(Qt::Key_N));
        QCOMPARE(w.toolKind(), gui::ToolKind::navigate);
        screenshot(w, "acceptance-6-exported");
    }
};

QTEST_MAIN(TestAcceptance)
#include "test_acceptance.moc"