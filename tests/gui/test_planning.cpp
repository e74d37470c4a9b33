// Planning on the worker thread: the plan runs off the GUI thread, the GUI keeps processing
// events while it runs, Cancel stops it; planner errors show in the Route dock and status bar;
// a time limit too short for the query shows its one-line error and the next plan works;
// the real Swellendam map when ../shared/data is present.

#include <atomic>
#include <condition_variable>
#include <mutex>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QUndoStack>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "gui/commands.hpp"
#include "gui/route_dock.hpp"
#include "gui/scene_overlay.hpp"
#include "gui/vehicle_dock.hpp"
#include "map/map_canvas.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/map/map_builder.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

/// Blocks the worker at the first planner stage until released (a gate the test controls).
struct Gate {
    std::mutex m;
    std::condition_variable cv;
    bool open = false;
    std::atomic<bool> reached{false};
    std::atomic<const QThread*> thread{nullptr};
    void wait() {
        thread = QThread::currentThread();
        reached = true;
        std::unique_lock lock(m);
        cv.wait(lock, [this] { return open; });
    }
    void release() {
        {
            std::lock_guard lock(m);
            open = true;
        }
        cv.notify_all();
    }
};

class TestPlanning : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { isolateSettings(); }

    void plansOffTheGuiThreadAndCancels() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        auto gate = std::make_shared<Gate>();
        s.setWorkerStageHook([gate](std::string_view) {
            if (!gate->open) gate->wait();
        });
        QSignalSpy progress(&s, &gui::Session::planProgress);
        QVERIFY(w->plan());
        QVERIFY(s.planning());
        QVERIFY(waitFor([&] { return gate->reached.load(); }, 30000));
        QVERIFY(gate->thread.load() != QThread::currentThread());
        // While the worker sits in the planner, the GUI thread still runs timers and repaints.
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&] { ++ticks; });
        timer.start(10);
        QVERIFY(waitFor([&] { return ticks >= 5; }, 5000));
        w->canvas().viewport()->repaint();
        QVERIFY(w->routeDock().cancelButton()->isEnabled());
        QVERIFY(!w->routeDock().planButton()->isEnabled());
        // Cancel (the Route dock's button), then let the worker go on: the plan stops.
        QTest::mouseClick(w->routeDock().cancelButton(), Qt::LeftButton);
        gate->release();
        QVERIFY(s.waitIdle(30000));
        QVERIFY(!s.planning());
        QVERIFY(s.lastOutcome().has_value());
        QCOMPARE(s.lastOutcome()->result.status, planner::PlanStatus::cancelled);
        QVERIFY(s.lastOutcome()->thread != QThread::currentThread());
        QVERIFY(progress.count() >= 1);
        QVERIFY(w->overlay().routeItem(route::SegmentKind::offroad) == nullptr);
        QVERIFY(w->routeDock().planButton()->isEnabled());

        // Without the gate, the next plan completes, on the worker thread, and is drawn.
        s.setWorkerStageHook({});
        QVERIFY(w->plan());
        QVERIFY(s.waitIdle(60000));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        QVERIFY(s.lastOutcome()->thread != QThread::currentThread());
        int drawn = 0;
        for (int k = 0; k < route::kSegmentKindCount; ++k)
            drawn += w->overlay().routeItem(static_cast<route::SegmentKind>(k)) != nullptr;
        QVERIFY(drawn >= 1);
        // The Route dock lists the length.
        QVERIFY(w->routeDock().statusText().contains(
            QString::number(s.lastOutcome()->result.route.length_m(), 'f', 1)));
    }

    // The map is prepared on the worker once it is loaded (status bar message): the first plan
    // builds none of the planner's structures, and the Route dock shows its query time apart.
    void theMapIsPreparedOnLoadAndTheFirstPlanBuildsNothing() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        QVERIFY(s.waitIdle(60000));
        QVERIFY(!s.preparing());
        QVERIFY(w->plan());
        QVERIFY(s.waitIdle(60000));
        const auto& r = s.lastOutcome()->result;
        QVERIFY2(r.ok(), r.error.c_str());
        for (const char* key : {"clearance_grid", "comfort_grid", "trail_network", "passages",
                                "grid_parts", "cost_field", "wavefront_raster"})
            QCOMPARE(r.times.get(key), 0.0);
        QVERIFY(r.times.get("total") > 0.0);
        QCOMPARE(w->routeDock().figure(tr("Preparation")), tr("none (ready before the query)"));
        QVERIFY(w->routeDock().figure(tr("Query time")).endsWith(" s"));
        // A reload of the layers prepares again (once, not cancelled), and the next plan again
        // builds nothing.
        QSignalSpy started(&s, &gui::Session::preparationStarted);
        QSignalSpy finished(&s, &gui::Session::preparationFinished);
        s.setLayers(s.layers());
        QVERIFY(s.waitIdle(60000));
        QCOMPARE(started.count(), 1);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(1).toBool(), false);
        QVERIFY(finished.at(0).at(0).toDouble() > 0.0);
        QVERIFY(w->plan());
        QVERIFY(s.waitIdle(60000));
        QVERIFY(s.lastOutcome()->result.ok());
        QCOMPARE(s.lastOutcome()->result.times.get("clearance_grid"), 0.0);
    }

    void editDuringPlanRestartsIt() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        auto gate = std::make_shared<Gate>();
        s.setWorkerStageHook([gate](std::string_view) {
            if (!gate->open) gate->wait();
        });
        QVERIFY(w->plan());
        QVERIFY(waitFor([&] { return gate->reached.load(); }, 30000));
        // Move the goal while the plan runs: the builder is not touched, the plan is cancelled
        // and re-run with the new goal.
        auto goal = *s.pose(gui::PoseRole::goal);
        goal.position_m.x -= 20.0;
        s.undoStack()->push(new gui::SetPoseCommand(s, gui::PoseRole::goal, goal));
        gate->release();
        s.setWorkerStageHook({});
        QVERIFY(s.waitIdle(60000));
        QVERIFY(s.lastOutcome()->result.ok());
        const auto end = s.lastOutcome()->result.route.polyline_m().back();
        QVERIFY(std::hypot(end.x - goal.position_m.x, end.y - goal.position_m.y) < 1.0);
    }

    void startInsideABuildingIsAnError() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        // The centre of the first building of the demo map.
        const auto* b = s.builder();
        std::optional<geo::XY> in_building;
        for (const auto& f : b->features())
            if (f.cls == map::FeatureClass::obstacle && !f.polygons.empty()) {
                double x = 0, y = 0;
                const auto& ring = f.polygons.front().front();
                for (const auto& p : ring) {
                    x += p.x;
                    y += p.y;
                }
                const auto g = geo::XY{x / ring.size(), y / ring.size()};
                const int c = int(g.x), r = int(g.y);
                if (b->map().at(c, r) == map::CellClass::obstacle) {
                    in_building = b->frame().grid().grid_to_planning(g.x, g.y);
                    break;
                }
            }
        QVERIFY(in_building);
        s.undoStack()->push(
            new gui::SetPoseCommand(s, gui::PoseRole::start, planner::Pose{*in_building, 90.0}));
        QVERIFY(w->plan());
        QVERIFY(s.waitIdle(60000));
        QCOMPARE(s.lastOutcome()->result.status, planner::PlanStatus::start_blocked);
        const QString error = QString::fromStdString(s.lastOutcome()->result.error);
        QVERIFY(!error.isEmpty());
        QVERIFY2(w->routeDock().statusText().contains(error.toHtmlEscaped()),
                 qPrintable(w->routeDock().statusText()));
        QCOMPARE(w->statusBar()->currentMessage(), error);
        QVERIFY(w->isVisible());
        // Planning without a goal: a one-line reason, nothing starts.
        s.undoStack()->push(new gui::SetPoseCommand(s, gui::PoseRole::goal, std::nullopt));
        QVERIFY(!w->plan());
        QVERIFY(w->lastError().contains("goal", Qt::CaseInsensitive));
        QVERIFY(!s.planning());
    }

    // A river crossed only by a 2.3 m track bridge (the car needs 2.4 m): the plan fails and the
    // Route dock names the bridge, its width and the need (issue 25).
    /// A 200 x 200 m map at 1 m (UTM 34S, west 455000, north 6234000): a river across it at
    /// y = 100 m, a track down x = 100 m over it on a bridge bridge_width_m wide, a gate on the
    /// track node at y = 60 m (where two of its pieces meet); writes base.tif, water.geojson and
    /// tracks.geojson into tmp.
    static bool writeBridgeMap(const QTemporaryDir& tmp, double bridge_width_m) {
        geo::ensure_gdal();
        // 200 x 200 m at 1 m in UTM 34S, west 455000, north 6234000.
        const QString raster = tmp.filePath("base.tif");
        {
            GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
            std::unique_ptr<GDALDataset> ds(
                drv->Create(raster.toUtf8().constData(), 200, 200, 1, GDT_Byte, nullptr));
            if (!ds) return false;
            double gt[6] = {455000.0, 1.0, 0.0, 6234000.0, 0.0, -1.0};
            ds->SetGeoTransform(gt);
            OGRSpatialReference utm;
            utm.importFromEPSG(32734);
            ds->SetSpatialRef(&utm);
        }
        const auto line = [](double u0, double v0, double u1, double v1) {
            return QStringLiteral("{\"type\":\"LineString\",\"coordinates\":[[%1,%2],[%3,%4]]}")
                .arg(455000.0 + u0, 0, 'f', 3)
                .arg(6234000.0 - v0, 0, 'f', 3)
                .arg(455000.0 + u1, 0, 'f', 3)
                .arg(6234000.0 - v1, 0, 'f', 3);
        };
        const auto collection = [](const QStringList& features) {
            return QStringLiteral(
                       "{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\","
                       "\"properties\":{\"name\":\"urn:ogc:def:crs:EPSG::32734\"}},"
                       "\"features\":[%1]}")
                .arg(features.join(','));
        };
        const auto feature = [](const QString& props, const QString& geom) {
            return QStringLiteral("{\"type\":\"Feature\",\"properties\":%1,\"geometry\":%2}")
                .arg(props, geom);
        };
        const QString water = tmp.filePath("water.geojson");
        const QString tracks = tmp.filePath("tracks.geojson");
        const auto write = [](const QString& path, const QString& text) {
            QFile f(path);
            return f.open(QIODevice::WriteOnly) && f.write(text.toUtf8()) == text.toUtf8().size();
        };
        if (!write(water,
                   collection({feature("{\"waterway\":\"river\"}", line(-150, 100, 350, 100))})))
            return false;
        if (!write(tracks, collection({feature(QStringLiteral("{\"highway\":\"track\",\"bridge\":"
                                                              "\"yes\",\"width\":\"%1\"}")
                                                   .arg(bridge_width_m),
                                               line(100, 88, 100, 112)),
                                       feature("{\"highway\":\"track\"}", line(100, 20, 100, 60)),
                                       feature("{\"highway\":\"track\"}", line(100, 60, 100, 88)),
                                       feature("{\"highway\":\"track\"}", line(100, 112, 100, 180)),
                                       feature("{\"barrier\":\"gate\"}",
                                               QStringLiteral("{\"type\":\"Point\",\"coordinates\":"
                                                              "[455100.0,6233940.0]}"))})))
            return false;
        return true;
    }

    /// Opens writeBridgeMap's map in w, puts the start at (start_u, start_v) and the goal at
    /// (goal_u, goal_v) (metres east and south of its north-west corner), both heading south,
    /// plans and waits for the outcome; false when any step fails.
    static bool planOnBridgeMap(gui::MainWindow& w, const QTemporaryDir& tmp, double start_u,
                                double start_v, double goal_u, double goal_v) {
        w.show();
        w.openMap(tmp.filePath("base.tif"), {{tmp.filePath("water.geojson"), std::nullopt},
                                             {tmp.filePath("tracks.geojson"), std::nullopt}});
        if (!waitFor([&] { return w.session().hasMap() && w.session().waitIdle(10); }, 60000))
            return false;
        auto& s = w.session();
        const auto& g = s.frame()->grid();
        s.setPose(gui::PoseRole::start,
                  planner::Pose{
                      g.grid_to_planning(start_u / g.cell_size_m, start_v / g.cell_size_m), 180.0});
        s.setPose(gui::PoseRole::goal,
                  planner::Pose{g.grid_to_planning(goal_u / g.cell_size_m, goal_v / g.cell_size_m),
                                180.0});
        return w.plan() && s.waitIdle(120000) &&
               waitFor([&] { return s.lastOutcome().has_value(); }, 10000);
    }

    void theRouteDockListsTheBridgeAndTheGateTheRouteCrosses() {
        QTemporaryDir tmp;
        QVERIFY(writeBridgeMap(tmp, 4.0));
        gui::MainWindow w;
        QVERIFY(planOnBridgeMap(w, tmp, 100.0, 30.0, 100.0, 170.0));
        const auto& s = w.session();
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        // Down the track: the gate at 60 m (30 m from the start), then the bridge over the river.
        const auto& c = s.lastOutcome()->crossings;
        QCOMPARE(c.size(), std::size_t{2});
        QCOMPARE(c[0].kind, std::string("gate"));
        QCOMPARE(c[1].kind, std::string("bridge"));
        QVERIFY(std::abs(c[0].along_m - 30.0) < 3.0);
        QVERIFY(std::abs(c[1].along_m - 70.0) < 3.0);
        QCOMPARE(w.routeDock().figure(QStringLiteral("Crossings")),
                 QStringLiteral("1 × gate, 1 × bridge"));
        const QString tip = w.routeDock().figureToolTip(QStringLiteral("Crossings"));
        QVERIFY2(
            tip.contains(QStringLiteral("gate at ")) && tip.contains(QStringLiteral("bridge at ")),
            qPrintable(tip));
    }

    void aTooNarrowBridgeIsNamedInTheRouteDock() {
        QTemporaryDir tmp;
        QVERIFY(writeBridgeMap(tmp, 2.3));
        gui::MainWindow w;
        QVERIFY(planOnBridgeMap(w, tmp, 80.0, 40.0, 120.0, 160.0));
        const auto& s = w.session();
        QCOMPARE(s.lastOutcome()->result.status, planner::PlanStatus::unreachable);
        const QString row = w.routeDock().figure(QStringLiteral("Narrowest passage"));
        QVERIFY2(row.startsWith("bridge at ") &&
                     row.endsWith(": 2.30 m wide (the vehicle needs 2.40 m)"),
                 qPrintable(row));
        QVERIFY2(w.routeDock().statusText().contains("2.3 m wide; the vehicle needs 2.4 m"),
                 qPrintable(w.routeDock().statusText()));
    }

    void timeLimitErrorShowsAndTheWindowStaysUsable() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        auto& s = w->session();
        QVERIFY(s.waitIdle(30000));
        // Opposite corners of the demo map, purely off-road with A*: a search of some 10^5
        // expansions, far more than a millisecond.
        const auto* b = s.builder();
        const auto& grid = b->frame().grid();
        auto open_near = [&](double fx, double fy) -> std::optional<geo::XY> {
            const int c0 = int(fx * grid.width), r0 = int(fy * grid.height);
            for (int rad = 0; rad < 200; rad += 2)
                for (int dr = -rad; dr <= rad; dr += 2)
                    for (int dc = -rad; dc <= rad; dc += 2) {
                        bool ok = true;  // a 10 m square of open ground
                        for (int y = -10; y <= 10 && ok; ++y)
                            for (int x = -10; x <= 10 && ok; ++x)
                                ok = b->map().contains(c0 + dc + x, r0 + dr + y) &&
                                     b->map().at(c0 + dc + x, r0 + dr + y) == map::CellClass::free;
                        if (ok) return grid.grid_to_planning(c0 + dc + 0.5, r0 + dr + 0.5);
                    }
            return std::nullopt;
        };
        const auto a = open_near(0.08, 0.08), z = open_near(0.92, 0.92);
        QVERIFY(a && z);
        s.undoStack()->push(
            new gui::SetPoseCommand(s, gui::PoseRole::start, planner::Pose{*a, std::nullopt}));
        s.undoStack()->push(
            new gui::SetPoseCommand(s, gui::PoseRole::goal, planner::Pose{*z, std::nullopt}));

        // The settings through the Vehicle & planner dock's widgets.
        auto& dock = w->vehicleDock();
        auto* trails = dock.findChild<QCheckBox*>("useTrails");
        auto* limit = dock.findChild<QDoubleSpinBox*>("timeLimit");
        QVERIFY(trails && limit);
        trails->setChecked(false);
        auto* search = dock.findChild<QComboBox*>("search");
        QVERIFY(search);
        search->setCurrentIndex(search->findData(int(planner::SearchMethod::astar)));
        limit->setValue(limit->minimum());
        QCOMPARE(s.settings().time_limit_s, 0.001);
        QCOMPARE(s.settings().search, planner::SearchMethod::astar);
        QVERIFY(!s.settings().use_trails);

        QVERIFY(w->plan());
        QVERIFY(s.waitIdle(60000));
        QVERIFY(s.lastOutcome().has_value());
        QCOMPARE(s.lastOutcome()->result.status, planner::PlanStatus::time_limit);
        const QString error = QString::fromStdString(s.lastOutcome()->result.error);
        QCOMPARE(error, QStringLiteral("no route within the 0.001 s time limit"));
        QVERIFY2(w->routeDock().statusText().contains(error.toHtmlEscaped()),
                 qPrintable(w->routeDock().statusText()));
        QCOMPARE(w->statusBar()->currentMessage(), error);
        QCOMPARE(w->lastError(), error);
        QVERIFY(w->overlay().routeItem(route::SegmentKind::offroad) == nullptr);
        QVERIFY(w->isVisible());
        QVERIFY(w->routeDock().planButton()->isEnabled());
        QVERIFY(!w->routeDock().cancelButton()->isEnabled());

        // A normal limit: the same query is planned, drawn, and the error is gone.
        limit->setValue(10.0);
        QCOMPARE(s.settings().time_limit_s, 10.0);
        QTest::mouseClick(w->routeDock().planButton(), Qt::LeftButton);
        QVERIFY(s.waitIdle(120000));
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        int drawn = 0;
        for (int k = 0; k < route::kSegmentKindCount; ++k)
            drawn += w->overlay().routeItem(static_cast<route::SegmentKind>(k)) != nullptr;
        QVERIFY(drawn >= 1);
        QVERIFY(!w->routeDock().statusText().contains(error));
        QVERIFY(w->routeDock().statusText().contains(
            QString::number(s.lastOutcome()->result.route.length_m(), 'f', 1)));
        QVERIFY(w->lastError().isEmpty());
    }

    void swellendamPlanWithMeasuredResponsiveness() {
        const QDir data(QStringLiteral(OFFROAD_SHARED_DATA_DIR) + "/swellendam");
        if (!data.exists("ortho_3420B_wgs84.tif")) QSKIP("../shared/data/swellendam not present");
        gui::MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto settings = w.session().settings();
        settings.cell_size_m = 0.5;  // as the CLI runs it there
        w.session().setSettings(settings);
        QList<gui::LayerSpec> layers;
        for (const char* f : {"trails", "roads", "buildings", "water", "rivers", "protected_areas"})
            layers.append({data.absoluteFilePath(QString(f) + ".geojson"), std::nullopt});
        QElapsedTimer load;
        load.start();
        w.openMap(data.absoluteFilePath("ortho_3420B_wgs84.tif"), layers);
        QVERIFY(waitFor([&] { return w.session().hasMap() && w.session().idle(); }, 300000));
        qInfo("Swellendam map loaded on the worker in %.2f s", load.elapsed() / 1000.0);
        auto& s = w.session();
        // Start and goal as in the README example.
        const auto a = s.frame()->wgs84_to_planning(20.5025, -34.0092);
        const auto b = s.frame()->wgs84_to_planning(20.5113, -34.0005);
        QVERIFY(a && b);
        s.setPose(gui::PoseRole::start, planner::Pose{*a, 126.0});
        s.setPose(gui::PoseRole::goal, planner::Pose{*b, std::nullopt});
        // Measure the GUI thread's longest gap between 5 ms timer ticks while planning.
        QElapsedTimer gap;
        gap.start();
        qint64 worst = 0;
        QTimer probe;
        connect(&probe, &QTimer::timeout, [&] {
            worst = std::max(worst, gap.elapsed());
            gap.restart();
            w.canvas().viewport()->update();
        });
        QVERIFY(w.plan());
        probe.start(5);
        gap.restart();
        QVERIFY(s.waitIdle(300000));
        probe.stop();
        QVERIFY(s.lastOutcome().has_value());
        qInfo(
            "Swellendam plan: %s in %.2f s; longest GUI event-loop gap %lld ms; last paint %.1f ms",
            s.lastOutcome()->result.ok() ? "ok" : s.lastOutcome()->result.error.c_str(),
            s.lastOutcome()->wall_s, worst, w.canvas().lastPaintMs());
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        // Cancel a second plan a moment after it started (the clearance grid is cached now, so
        // this cancels the search).
        s.setPose(gui::PoseRole::goal, planner::Pose{*b, 200.0});
        QElapsedTimer cancel_t;
        QVERIFY(w.plan());
        QTimer::singleShot(30, [&] {
            cancel_t.start();
            w.cancelPlan();
        });
        QVERIFY(s.waitIdle(300000));
        qInfo("second plan: %s; %lld ms from Cancel to idle",
              std::string(planner::to_string(s.lastOutcome()->result.status)).c_str(),
              cancel_t.isValid() ? cancel_t.elapsed() : -1LL);
    }
};

QTEST_MAIN(TestPlanning)
#include "test_planning.moc"
