// offroad-canvas-bench: frame-time benchmark of the map canvas (a measurement, not a test: ctest
// does not run it). A 1920x1080 view, a scripted sequence of pans and zooms, paint time per frame
// right after each move (tile misses) and once tiles settled, reported with qInfo ("canvas_bench"
// lines); it stops with a failure only when it cannot measure (raster does not open, tiles never
// settle). Run: QT_QPA_PLATFORM=offscreen build/release/bench/offroad-canvas-bench; another raster:
// OFFROAD_BENCH_RASTER=/tmp/map1/base.tif [OFFROAD_BENCH_LAYERS=dir].

#include <algorithm>
#include <memory>
#include <vector>

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include "map/map_canvas.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"

using offroad::mapview::MapCanvas;

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto i =
        std::size_t(std::clamp(p * double(v.size() - 1) + 0.5, 0.0, double(v.size() - 1)));
    return v[i];
}

/// Repaints until no visible tile is pending; returns false on timeout.
bool settle(MapCanvas& canvas, int timeout_ms = 60000) {
    QElapsedTimer t;
    t.start();
    do {
        canvas.viewport()->repaint();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (!canvas.tilesPending()) return true;
        QTest::qWait(1);
    } while (t.elapsed() < timeout_ms);
    return false;
}

struct Run {
    QString name;
    QString raster;
    QStringList layers;
    std::optional<double> cell;
};

}  // namespace

class TestCanvasBench : public QObject {
    Q_OBJECT
  private slots:
    void frames_data();
    void frames();
};

void TestCanvasBench::frames_data() {
    QTest::addColumn<QString>("raster");
    QTest::addColumn<QString>("layers");  // directory of *.geojson layers, may be empty
    QTest::addColumn<bool>("overlay");
    const QString sw = QStringLiteral(OFFROAD_SHARED_DATA_DIR "/swellendam");
    QTest::newRow("swellendam") << sw + "/ortho_3420B_wgs84.tif" << sw << false;
    QTest::newRow("swellendam+overlay") << sw + "/ortho_3420B_wgs84.tif" << sw << true;
    QTest::newRow("demo") << QStringLiteral(OFFROAD_DEMO_DIR "/base.tif")
                          << QStringLiteral(OFFROAD_DEMO_DIR) << false;
    const QString extra = qEnvironmentVariable("OFFROAD_BENCH_RASTER");
    if (!extra.isEmpty())
        QTest::newRow("custom") << extra << qEnvironmentVariable("OFFROAD_BENCH_LAYERS") << false;
}

void TestCanvasBench::frames() {
    QFETCH(QString, raster);
    QFETCH(QString, layers);
    QFETCH(bool, overlay);
    if (!QFileInfo::exists(raster)) QSKIP(qPrintable("raster absent: " + raster));
    const QString name = QString::fromLatin1(QTest::currentDataTag());

    // A fresh overview cache: the first open includes building it.
    QTemporaryDir cache;
    QVERIFY(cache.isValid());
    qputenv("OFFROAD_CACHE_DIR", cache.path().toUtf8());

    MapCanvas canvas;
    canvas.setFrameShape(QFrame::NoFrame);
    canvas.resize(1920, 1080);
    canvas.show();
    QVERIFY(QTest::qWaitForWindowExposed(&canvas));

    QElapsedTimer open_timer;
    open_timer.start();
    QString error;
    QVERIFY2(canvas.openRaster(raster, &error), qPrintable(error));
    const double open_ms = double(open_timer.nsecsElapsed()) / 1e6;
    QVERIFY(settle(canvas));
    const double first_frame_ms = double(open_timer.nsecsElapsed()) / 1e6;
    QTRY_VERIFY_WITH_TIMEOUT(!canvas.overviewsBuilding(), 600000);
    const double overview_ms = double(open_timer.nsecsElapsed()) / 1e6;
    const bool built = !canvas.overviewCachePath().isEmpty();

    // Vector layers and (optionally) the class overlay, as the app shows them.
    std::unique_ptr<offroad::geo::GeoRaster> geo;
    std::unique_ptr<offroad::map::MapBuilder> builder;
    std::size_t features = 0;
    if (!layers.isEmpty()) {
        geo = std::make_unique<offroad::geo::GeoRaster>(raster.toStdString());
        builder = std::make_unique<offroad::map::MapBuilder>(
            *geo, name.startsWith("swellendam") ? std::optional<double>(0.5) : std::nullopt);
        offroad::common::Diagnostics d;
        for (const QString& f : QDir(layers).entryList({"*.geojson"}, QDir::Files)) {
            try {
                builder->add_layer(
                    {QDir(layers).filePath(f).toStdString(), std::nullopt, std::nullopt}, d);
            } catch (const std::exception& e) {
                qWarning("%s", e.what());
            }
        }
        if (overlay) builder->build();
        QElapsedTimer t;
        t.start();
        canvas.setFeatures(*builder);
        const double features_ms = double(t.nsecsElapsed()) / 1e6;
        features = builder->features().size();
        double overlay_ms = 0.0;
        if (overlay) {
            t.restart();
            canvas.setClassOverlay(*builder);
            canvas.setClassOverlayOpacity(0.5);
            overlay_ms = double(t.nsecsElapsed()) / 1e6;
        }
        qInfo("canvas_bench %s: setFeatures %zu features %.0f ms, setClassOverlay %.0f ms",
              qPrintable(name), features, features_ms, overlay_ms);
    }
    QVERIFY(settle(canvas));

    // The script: zoom in about several points, pan around, zoom back out.
    std::vector<std::function<void()>> steps;
    const QPointF centre(960, 540);
    for (const QPointF at : {QPointF(960, 540), QPointF(500, 300), QPointF(1400, 800)})
        for (int i = 0; i < 6; ++i) steps.emplace_back([&canvas, at] { canvas.zoomBy(1.25, at); });
    for (const QPoint d : {QPoint(120, 0), QPoint(0, 120), QPoint(-120, 0), QPoint(0, -120),
                           QPoint(200, 150), QPoint(-200, -150), QPoint(300, 0), QPoint(0, 300)})
        for (int i = 0; i < 3; ++i)
            steps.emplace_back(
                [&canvas, d] { canvas.centreOn(canvas.mapToScene(QPoint(960, 540) + d)); });
    for (int i = 0; i < 14; ++i)
        steps.emplace_back([&canvas, centre] { canvas.zoomBy(1 / 1.25, centre); });
    for (int i = 0; i < 8; ++i)
        steps.emplace_back(
            [&canvas] { canvas.centreOn(canvas.mapToScene(QPoint(960 + 150, 540 + 100))); });

    std::vector<double> miss_frames;     // painted right after the move (tiles may be missing)
    std::vector<double> settled_frames;  // painted again once every visible tile is decoded
    int miss_count = 0;
    for (const auto& step : steps) {
        step();
        canvas.viewport()->repaint();
        miss_frames.push_back(canvas.lastPaintMs());
        if (canvas.tilesPending()) ++miss_count;
        QVERIFY(settle(canvas));
        canvas.viewport()->repaint();
        settled_frames.push_back(canvas.lastPaintMs());
        if (qEnvironmentVariableIsSet("OFFROAD_BENCH_VERBOSE"))
            qInfo("  step %zu zoom %.3f: %.1f ms", settled_frames.size(), canvas.transform().m11(),
                  settled_frames.back());
    }
    QCOMPARE(settled_frames.size(), steps.size());
    for (const double ms : settled_frames) QVERIFY(ms > 0.0);

    qInfo(
        "canvas_bench %s 1920x1080: median paint %.1f ms, p95 %.1f ms (settled, %zu frames); "
        "with tile misses median %.1f ms, p95 %.1f ms (%d of %zu frames missed tiles); "
        "first frame %.0f ms (openRaster %.0f ms); overviews %s %.0f ms; %zu features%s",
        qPrintable(name), percentile(settled_frames, 0.5), percentile(settled_frames, 0.95),
        settled_frames.size(), percentile(miss_frames, 0.5), percentile(miss_frames, 0.95),
        miss_count, miss_frames.size(), first_frame_ms, open_ms, built ? "built in" : "not needed,",
        overview_ms, features, overlay ? ", class overlay on" : "");
}

QTEST_MAIN(TestCanvasBench)
#include "canvas_bench.moc"
