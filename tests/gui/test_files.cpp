// Files: the route exported as GeoJSON and GPX reads back with OGR and matches the route; user
// areas export/import round trip; projects; broken inputs show one-line errors and leave the
// window usable.

#include <memory>

#include <QAction>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <QTableWidget>

#include "gui/files.hpp"
#include "gui/layers_dock.hpp"
#include "gui/route_dock.hpp"
#include "map/map_canvas.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

namespace {
struct DsCloser {
    void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Ds = std::unique_ptr<GDALDataset, DsCloser>;
Ds openVector(const QString& path) {
    return Ds(static_cast<GDALDataset*>(GDALOpenEx(
        path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
}

bool planAndWait(gui::MainWindow& w) {
    w.action("actionPlan")->trigger();
    return w.session().waitIdle(60000) && w.session().lastOutcome() &&
           w.session().lastOutcome()->result.ok();
}
}  // namespace

class TestFiles : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        isolateSettings();
        GDALAllRegister();
    }

    // Compressed OSM and GeoJSON files are vector layers (read through /vsigzip/; a .bz2 one gets
    // its one-line refusal when added), other compressed files are not.
    void compressedVectorFilesAreToldByTheirInnerSuffix() {
        QCOMPARE(gui::fileKind("/data/krems.osm.gz"), gui::FileKind::vector);
        QCOMPARE(gui::fileKind("/data/roads.geojson.gz"), gui::FileKind::vector);
        QCOMPARE(gui::fileKind("/data/ROADS.GEOJSON.GZ"), gui::FileKind::vector);
        QCOMPARE(gui::fileKind("/data/extract.osm.bz2"), gui::FileKind::vector);
        QCOMPARE(gui::fileKind("/data/notes.txt.gz"), gui::FileKind::unknown);
        QCOMPARE(gui::fileKind("/data/archive.gz"), gui::FileKind::unknown);
    }

    void routeExportsReadBackWithOgr() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QTemporaryDir tmp;
        QVERIFY(!w->exportRoute(tmp.filePath("none.geojson"), false));  // no route yet
        QVERIFY(w->lastError().contains("plan", Qt::CaseInsensitive));
        QVERIFY(planAndWait(*w));
        const auto& r = w->session().lastOutcome()->result.route;
        const auto* frame = w->session().frame();

        const QString gj = tmp.filePath("route.geojson");
        QVERIFY(w->exportRoute(gj, false));
        Ds ds = openVector(gj);
        QVERIFY(ds);
        OGRLayer* layer = ds->GetLayer(0);
        QCOMPARE(int(layer->GetFeatureCount()), int(r.segments.size()) + 1);
        std::unique_ptr<OGRFeature> first(layer->GetNextFeature());
        QCOMPARE(QString(first->GetFieldAsString("role")), QString("route"));
        QVERIFY(std::abs(first->GetFieldAsDouble("length_m") - r.length_m()) < 0.01);
        const auto* line = first->GetGeometryRef()->toLineString();
        const auto s0 = frame->planning_to_wgs84(r.segments.front().points_m.front().x,
                                                 r.segments.front().points_m.front().y);
        QVERIFY(std::abs(line->getX(0) - s0->x) < 1e-6 && std::abs(line->getY(0) - s0->y) < 1e-6);
        int segments = 0;
        for (std::unique_ptr<OGRFeature> f(layer->GetNextFeature()); f;
             f.reset(layer->GetNextFeature())) {
            QCOMPARE(QString(f->GetFieldAsString("role")), QString("segment"));
            const int i = f->GetFieldAsInteger("index");
            QCOMPARE(QString(f->GetFieldAsString("kind")),
                     QString::fromStdString(std::string(
                         route::to_string(r.segments[static_cast<std::size_t>(i)].kind))));
            ++segments;
        }
        QCOMPARE(segments, int(r.segments.size()));

        const QString gpx = tmp.filePath("route.gpx");
        QVERIFY(w->exportRoute(gpx, true));
        Ds g = openVector(gpx);
        QVERIFY(g);
        OGRLayer* tracks = g->GetLayerByName("tracks");
        QVERIFY(tracks);
        QCOMPARE(int(tracks->GetFeatureCount()), 1);
        std::unique_ptr<OGRFeature> trk(tracks->GetNextFeature());
        const auto* mls = trk->GetGeometryRef()->toMultiLineString();
        QCOMPARE(mls->getNumGeometries(), int(r.segments.size()));
        OGRLayer* points = g->GetLayerByName("track_points");
        QVERIFY(points);
        std::size_t npts = 0;
        for (const auto& s : r.segments) npts += s.points_m.size();
        QCOMPARE(std::size_t(points->GetFeatureCount()), npts);

        // A path that cannot be written: error, no crash.
        QVERIFY(!w->exportRoute("/nonexistent-dir/x/route.geojson", false));
        QVERIFY(w->lastError().contains("nonexistent-dir"));
    }

    void areasRoundTrip() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        // Add a passable triangle to the demo's keep-out area.
        w->setTool(gui::ToolKind::passable);
        click(*w, QPointF(300, 900));
        click(*w, QPointF(400, 900));
        doubleClick(*w, QPointF(350, 980));
        QCOMPARE(s.areas().size(), std::size_t{2});
        const auto before = s.areas();
        QTemporaryDir tmp;
        const QString path = tmp.filePath("areas.geojson");
        QVERIFY(w->exportAreas(path));
        Ds ds = openVector(path);
        QVERIFY(ds);
        QCOMPARE(int(ds->GetLayer(0)->GetFeatureCount()), 2);
        ds.reset();
        // Delete both (undo stack), import: same classes and vertices (to 1e-7 deg ~ 1 cm).
        s.undoStack()->clear();
        for (const auto& [id, a] : before) s.removeArea(id);
        QCOMPARE(s.areas().size(), std::size_t{0});
        QVERIFY(w->importAreas(path));
        QCOMPARE(s.areas().size(), std::size_t{2});
        auto it = s.areas().begin();
        for (const auto& [id, a] : before) {
            QCOMPARE(it->second.kind, a.kind);
            QCOMPARE(it->second.ring_m.size(), a.ring_m.size());
            // RFC 7946 may reverse the ring (outer rings counter-clockwise): match vertex sets.
            for (const auto& p : a.ring_m) {
                double best = 1e9;
                for (const auto& q : it->second.ring_m)
                    best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
                QVERIFY2(best < 0.05, qPrintable(QString("vertex off by %1 m").arg(best)));
            }
            ++it;
        }
        // The import is one undo step.
        QCOMPARE(s.undoStack()->count(), 1);
        w->action("actionUndo")->trigger();
        QCOMPARE(s.areas().size(), std::size_t{0});
        QVERIFY(s.waitIdle(30000));
    }

    void projectRoundTrip() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QTemporaryDir tmp;
        const QString path = tmp.filePath("demo.offroad");
        QVERIFY(w->saveProject(path));
        const auto start = *w->session().pose(gui::PoseRole::start);
        const std::size_t layers = w->session().layers().size();
        gui::MainWindow w2;
        w2.show();
        w2.openFiles({path});
        QVERIFY(waitFor(
            [&] {
                return w2.session().hasMap() && w2.session().waitIdle(10) &&
                       w2.session().pose(gui::PoseRole::start).has_value();
            },
            60000));
        QCOMPARE(std::size_t(w2.session().layers().size()), layers);
        QCOMPARE(w2.session().areas().size(), w->session().areas().size());
        const auto s2 = *w2.session().pose(gui::PoseRole::start);
        QVERIFY(std::hypot(s2.position_m.x - start.position_m.x,
                           s2.position_m.y - start.position_m.y) < 0.05);
        QVERIFY(std::abs(*s2.bearing_deg - *start.bearing_deg) < 1e-9);
        QVERIFY(w2.recentFiles().contains(QFileInfo(path).absoluteFilePath()));
    }

    void brokenFilesShowErrorsAndKeepTheWindowUsable() {
        QTemporaryDir tmp;
        const QString bad_tif = tmp.filePath("broken.tif");
        {
            QFile f(bad_tif);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("this is not a GeoTIFF\n");
        }
        const QString bad_json = tmp.filePath("broken.geojson");
        {
            QFile f(bad_json);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{ \"type\": \"FeatureCollection\", \"features\": [ {{{ ");
        }
        gui::MainWindow w;
        w.setDemoDir(OFFROAD_DEMO_DIR);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // A broken raster: one-line error in the status bar and Route dock, no map.
        w.openFiles({bad_tif});
        QVERIFY(w.session().waitIdle(10000));
        QVERIFY(!w.lastError().isEmpty());
        QVERIFY(!w.lastError().contains('\n'));
        QVERIFY(w.lastError().contains("broken.tif"));
        QCOMPARE(w.statusBar()->currentMessage(), w.lastError());
        QVERIFY(!w.session().hasMap());
        // Layers without a map: an error, not a crash.
        w.openFiles({bad_json});
        QVERIFY(w.lastError().contains("map", Qt::CaseInsensitive));
        // A missing file.
        w.openFiles({tmp.filePath("missing.tif")});
        QVERIFY(w.lastError().contains("missing.tif"));
        // A map whose grid needs more memory than the budget: refused with one line naming the
        // grid and the budget, before it is built.
        qputenv("OFFROAD_MAX_MEMORY_MB", "20");
        QVERIFY(w.openDemo());  // the load runs on the worker; its error arrives when idle
        QVERIFY(waitFor(
            [&] {
                return w.session().waitIdle(10) && !w.lastError().isEmpty() &&
                       !w.lastError().contains("missing.tif");
            },
            30000));
        qunsetenv("OFFROAD_MAX_MEMORY_MB");
        QVERIFY2(w.lastError().contains("over the memory budget of 20 MB"),
                 qPrintable(w.lastError()));
        QVERIFY(w.lastError().contains("base.tif"));
        QVERIFY(!w.lastError().contains('\n'));
        QVERIFY(!w.session().hasMap());
        // The window is still usable: the demo map opens and plans.
        QVERIFY(w.openDemo());
        QVERIFY(waitFor([&] { return w.session().hasMap() && w.session().waitIdle(10); }, 60000));
        const auto layers = w.session().layers();
        QVERIFY(planAndWait(w));
        // A broken layer on a loaded map: error, the map and its layers stay as they were.
        w.openFiles({bad_json});
        QVERIFY(w.session().waitIdle(30000));
        QVERIFY2(w.lastError().contains("broken.geojson"), qPrintable(w.lastError()));
        QVERIFY(w.session().hasMap());
        QCOMPARE(w.session().layers(), layers);
        QCOMPARE(w.layersDock().layerTable()->rowCount(), int(layers.size()));
        // A broken raster on a loaded map leaves the map shown.
        w.openFiles({bad_tif});
        QVERIFY(w.session().hasMap());
        QCOMPARE(QFileInfo(w.canvas().rasterPath()).fileName(), QString("base.tif"));
        QVERIFY(planAndWait(w));
    }
};

QTEST_MAIN(TestFiles)
#include "test_files.moc"
