// Measurements on ../shared/data/swellendam at 0.5 m cells (skipped when absent), reported with
// qInfo, never asserted (project rule: no timing assertions): the longest GUI event-loop stall and
// frame paint while the map loads (and reloads) and while plans run; the latency from pressing
// the Route dock's Cancel to the worker reporting the plan cancelled, at 20/50/100/300 ms after
// the plan started, with the planner's preparation (clearance grids) still to do ("cold") and
// cached ("warm"), with the drivable stage on and trails off (the heaviest searches). The test
// asserts only that plans ran and that every cancelled plan stopped (the worker went idle) within
// 300 s. Summary lines start with "responsiveness:".

#include <algorithm>
#include <cmath>
#include <memory>

#include <QDir>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include "gui/route_dock.hpp"
#include "gui/vehicle_dock.hpp"
#include "map/map_canvas.hpp"
#include "offroad/map/map_builder.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

namespace {

/// Ticks every 5 ms on the GUI thread, asks the canvas for a frame each tick, and keeps the
/// longest gap between ticks and the longest frame painted.
class StallProbe {
  public:
    explicit StallProbe(mapview::MapCanvas& canvas) : canvas_(canvas) {
        QObject::connect(&timer_, &QTimer::timeout, [this] {
            worst_gap_ms_ = std::max(worst_gap_ms_, double(gap_.nsecsElapsed()) / 1e6);
            gap_.restart();
            worst_paint_ms_ = std::max(worst_paint_ms_, canvas_.lastPaintMs());
            canvas_.viewport()->update();
        });
    }
    void start() {
        worst_gap_ms_ = worst_paint_ms_ = 0.0;
        gap_.start();
        timer_.start(5);
    }
    void stop() { timer_.stop(); }
    double worstGapMs() const { return worst_gap_ms_; }
    double worstPaintMs() const { return worst_paint_ms_; }

  private:
    mapview::MapCanvas& canvas_;
    QTimer timer_;
    QElapsedTimer gap_;
    double worst_gap_ms_ = 0.0;
    double worst_paint_ms_ = 0.0;
};

}  // namespace

class TestResponsiveness : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { isolateSettings(); }

    void swellendamCancelAndStalls() {
        const QDir data(QStringLiteral(OFFROAD_SHARED_DATA_DIR) + "/swellendam");
        if (!data.exists("ortho_3420B_wgs84.tif"))
            QSKIP(qPrintable("Swellendam data absent (" + data.absolutePath() +
                             "): nothing to measure"));
        gui::MainWindow w;
        w.resize(1920, 1080);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto& s = w.session();
        gui::PlannerSettings settings = s.settings();
        settings.cell_size_m = 0.5;  // as the CLI runs it there
        settings.drivable = true;
        settings.use_trails = false;  // purely off-road: the longest grid and Hybrid A* searches
        w.vehicleDock().setSettings(settings);
        s.setSettings(settings);

        StallProbe probe(w.canvas());
        QList<gui::LayerSpec> layers;
        for (const char* f : {"trails", "roads", "buildings", "water", "rivers", "protected_areas"})
            layers.append({data.absoluteFilePath(QString(f) + ".geojson"), std::nullopt});
        QElapsedTimer load;
        load.start();
        probe.start();
        w.openMap(data.absoluteFilePath("ortho_3420B_wgs84.tif"), layers);
        QVERIFY(waitFor([&] { return s.hasMap() && s.idle() && !s.loading(); }, 300000));
        const double load_s = double(load.elapsed()) / 1000.0;
        QVERIFY(waitFor([&] { return !w.canvas().tilesPending(); }, 60000));
        probe.stop();
        qInfo(
            "responsiveness: map load %.2f s (%d x %d cells of 0.5 m); longest GUI stall %.0f ms, "
            "longest frame %.1f ms "
            "(load and first tiles)",
            load_s, s.frame()->grid().width, s.frame()->grid().height, probe.worstGapMs(),
            probe.worstPaintMs());

        // A reload of the same raster with the same layers: the new map is swapped in, the old
        // one (builder, planner caches) freed on the worker, the overlay given the worker's copy.
        {
            QSignalSpy loaded(&s, &gui::Session::mapLoaded);
            probe.start();
            load.restart();
            s.setLayers(layers);
            QVERIFY(
                waitFor([&] { return loaded.count() == 1 && s.idle() && !s.loading(); }, 300000));
            const double reload_s = double(load.elapsed()) / 1000.0;
            QVERIFY(waitFor([&] { return !w.canvas().tilesPending(); }, 60000));
            probe.stop();
            qInfo(
                "responsiveness: map reload %.2f s; longest GUI stall %.0f ms, longest frame %.1f "
                "ms",
                reload_s, probe.worstGapMs(), probe.worstPaintMs());
        }

        // Start and goal of the README example.
        const auto a = s.frame()->wgs84_to_planning(20.5025, -34.0092);
        const auto b = s.frame()->wgs84_to_planning(20.5113, -34.0005);
        QVERIFY(a && b);
        s.setPose(gui::PoseRole::start, planner::Pose{*a, 126.0});
        s.setPose(gui::PoseRole::goal, planner::Pose{*b, std::nullopt});

        QString stage;
        connect(&s, &gui::Session::planProgress, this, [&](const QString& st) { stage = st; });
        QElapsedTimer since_cancel;
        double latency_ms = -1.0;
        connect(&s, &gui::Session::planFinished, this, [&] {
            if (since_cancel.isValid() && latency_ms < 0)
                latency_ms = double(since_cancel.nsecsElapsed()) / 1e6;
        });

        // One plan with Cancel pressed `delay_ms` after it started; returns a summary line and sets
        // stopped when the worker went idle afterwards.
        auto cancelled_plan = [&](int delay_ms, const char* what, bool& stopped) {
            stopped = false;
            stage.clear();
            since_cancel.invalidate();
            latency_ms = -1.0;
            QString stage_at_cancel;
            probe.start();
            if (!w.plan()) return QString("plan did not start: %1").arg(w.lastError());
            QTimer::singleShot(delay_ms, this, [&] {
                stage_at_cancel = stage.isEmpty() ? QStringLiteral("(none yet)") : stage;
                since_cancel.start();
                QTest::mouseClick(w.routeDock().cancelButton(), Qt::LeftButton);
            });
            stopped = waitFor([&] { return since_cancel.isValid() && s.waitIdle(10); }, 300000);
            probe.stop();
            const auto& o = s.lastOutcome();
            if (latency_ms < 0 && o)
                return QString("%1 cancel at %2 ms: the plan had finished (%3, %4 s) before Cancel")
                    .arg(what)
                    .arg(delay_ms)
                    .arg(QString::fromStdString(std::string(planner::to_string(o->result.status))))
                    .arg(o->wall_s, 0, 'f', 3);
            const QString status =
                o ? QString::fromStdString(std::string(planner::to_string(o->result.status)))
                  : "none";
            return QString(
                       "%1 cancel at %2 ms during %3: %4 after %5 ms (longest GUI stall %6 ms, "
                       "frame %7 ms)")
                .arg(what)
                .arg(delay_ms)
                .arg(stage_at_cancel, status)
                .arg(latency_ms, 0, 'f', 0)
                .arg(probe.worstGapMs(), 0, 'f', 0)
                .arg(probe.worstPaintMs(), 0, 'f', 1);
        };

        // Cold: a clearance not planned with yet, so the plan starts with Planner::prepare.
        const std::vector<int> delays{20, 50, 100, 300};
        double c = settings.clearance_m();
        for (const int d : delays) {
            c += 0.05;
            settings.clearance_override_m = c;
            s.setSettings(settings);
            bool stopped = false;
            qInfo("responsiveness: %s", qPrintable(cancelled_plan(d, "cold", stopped)));
            QVERIFY2(stopped, "the cancelled cold plan did not stop within 300 s");
            QVERIFY(s.lastOutcome().has_value());
        }

        // A whole plan with the last clearance, measured (it includes the preparation when the
        // cancelled plans stopped inside it).
        probe.start();
        QElapsedTimer full;
        full.start();
        QVERIFY(w.plan());
        QVERIFY(s.waitIdle(300000));
        probe.stop();
        QVERIFY(s.lastOutcome().has_value());
        const auto& r = s.lastOutcome()->result;
        QStringList stages;
        for (const auto& [name, secs] : r.times.stages())
            stages << QString("%1 %2 s").arg(QString::fromStdString(name)).arg(secs, 0, 'f', 3);
        qInfo(
            "responsiveness: full plan %s in %.2f s (%s); longest GUI stall %.0f ms, longest frame "
            "%.1f ms",
            r.ok() ? "ok" : r.error.c_str(), double(full.elapsed()) / 1000.0,
            qPrintable(stages.join(", ")), probe.worstGapMs(), probe.worstPaintMs());

        // Warm: the same clearance, so the plan goes straight to the searches; a long query, from
        // the north end of the map to the south-east (~7 km off-road), so there is time to cancel.
        const auto& grid = s.frame()->grid();
        auto open_cell_near = [&](double fx, double fy) -> std::optional<geo::XY> {
            const auto* b = s.builder();
            const int c0 = int(fx * grid.width), r0 = int(fy * grid.height);
            for (int rad = 0; rad < 400; rad += 4)
                for (int dr = -rad; dr <= rad; dr += 4)
                    for (int dc = -rad; dc <= rad; dc += 4) {
                        const int c = c0 + dc, r = r0 + dr;
                        bool ok = true;  // a 10 m square of open ground
                        for (int y = -10; y <= 10 && ok; ++y)
                            for (int x = -10; x <= 10 && ok; ++x)
                                ok = b->map().contains(c + x, r + y) &&
                                     b->map().at(c + x, r + y) == map::CellClass::free;
                        if (ok) return grid.grid_to_planning(c + 0.5, r + 0.5);
                    }
            return std::nullopt;
        };
        const auto far_a = open_cell_near(0.4, 0.05), far_b = open_cell_near(0.8, 0.85);
        QVERIFY(far_a && far_b);
        s.setPose(gui::PoseRole::goal, planner::Pose{*far_b, std::nullopt});
        double bearing = 180.0;
        s.setPose(gui::PoseRole::start, planner::Pose{*far_a, bearing});
        probe.start();
        full.restart();
        QVERIFY(w.plan());
        QVERIFY(s.waitIdle(300000));
        probe.stop();
        {
            const auto& lr = s.lastOutcome()->result;
            QStringList st;
            for (const auto& [name, secs] : lr.times.stages())
                st << QString("%1 %2 s").arg(QString::fromStdString(name)).arg(secs, 0, 'f', 3);
            qInfo(
                "responsiveness: long warm plan (%.0f m apart) %s in %.2f s (%s); longest GUI "
                "stall %.0f ms, "
                "longest frame %.1f ms",
                std::hypot(far_a->x - far_b->x, far_a->y - far_b->y),
                lr.ok() ? "ok" : lr.error.c_str(), double(full.elapsed()) / 1000.0,
                qPrintable(st.join(", ")), probe.worstGapMs(), probe.worstPaintMs());
        }
        for (const int d : delays) {
            bearing += 5.0;  // a different start heading each time (nothing cached for it)
            s.setPose(gui::PoseRole::start, planner::Pose{*far_a, bearing});
            bool stopped = false;
            qInfo("responsiveness: %s", qPrintable(cancelled_plan(d, "warm", stopped)));
            QVERIFY2(stopped, "the cancelled warm plan did not stop within 300 s");
            QVERIFY(s.lastOutcome().has_value());
        }
    }
};

QTEST_MAIN(TestResponsiveness)
#include "test_responsiveness.moc"