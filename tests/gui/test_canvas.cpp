// Qt Test of the map canvas (widgets/map): opening rasters, georeference, tiled rendering,
// navigation, overview cache, feature layers, the class overlay and the background jobs behind
// tile decoding.

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QGraphicsItem>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <QWheelEvent>
#include <QtTest>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "map/background_jobs.hpp"
#include "map/canvas_tool.hpp"
#include "map/class_overlay.hpp"
#include "map/feature_layer.hpp"
#include "map/map_canvas.hpp"
#include "map/raster_source.hpp"
#include "map/scale_bar.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/crossings.hpp"
#include "offroad/map/map_builder.hpp"

using offroad::mapview::MapCanvas;
namespace map = offroad::map;

namespace {

QString demoRaster() {
    return QStringLiteral(OFFROAD_DEMO_DIR "/base.tif");
}
QString swellendamDir() {
    return QStringLiteral(OFFROAD_SHARED_DATA_DIR "/swellendam");
}
QString swellendamRaster() {
    return swellendamDir() + QStringLiteral("/ortho_3420B_wgs84.tif");
}

/// Repaints until every visible tile is decoded (or the timeout passes).
bool settle(MapCanvas& canvas, int timeout_ms = 20000) {
    QElapsedTimer t;
    t.start();
    do {
        canvas.viewport()->repaint();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        if (!canvas.tilesPending()) {
            canvas.viewport()->repaint();  // paint once more with everything in the cache
            if (!canvas.tilesPending()) return true;
        }
        QTest::qWait(5);
    } while (t.elapsed() < timeout_ms);
    return false;
}

/// The RGBA of one raster pixel read directly with GDAL.
std::array<int, 4> rasterPixel(const QString& path, int px, int py) {
    std::array<int, 4> out{0, 0, 0, 255};
    std::unique_ptr<GDALDataset> ds(
        GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!ds) return out;
    for (int b = 1; b <= std::min(4, ds->GetRasterCount()); ++b) {
        unsigned char v = 0;
        if (ds->GetRasterBand(b)->RasterIO(GF_Read, px, py, 1, 1, &v, 1, 1, GDT_Byte, 0, 0) ==
            CE_None)
            out[std::size_t(b - 1)] = v;
    }
    return out;
}

/// Mean RGB of a raster, read with GDAL at about 512 pixels across (nearest samples).
std::optional<std::array<double, 3>> rasterMean(const QString& path) {
    std::unique_ptr<GDALDataset> ds(
        GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!ds || ds->GetRasterCount() < 3) return std::nullopt;
    const int w = std::min(512, ds->GetRasterXSize());
    const int h = std::max(1, int(double(ds->GetRasterYSize()) * w / ds->GetRasterXSize()));
    std::array<double, 3> mean{};
    std::vector<unsigned char> buf(std::size_t(w) * std::size_t(h));
    for (int b = 1; b <= 3; ++b) {
        if (ds->GetRasterBand(b)->RasterIO(GF_Read, 0, 0, ds->GetRasterXSize(),
                                           ds->GetRasterYSize(), buf.data(), w, h, GDT_Byte, 0,
                                           0) != CE_None)
            return std::nullopt;
        double sum = 0.0;
        for (const unsigned char v : buf) sum += v;
        mean[std::size_t(b - 1)] = sum / double(buf.size());
    }
    return mean;
}

/// The viewport pixels that show the raster (its scene rectangle, 2 px in from its edges).
QRect mapRectInView(MapCanvas& canvas) {
    const QRect r =
        canvas.mapFromScene(QRectF(QPointF(0, 0), QSizeF(canvas.rasterSize()))).boundingRect();
    return r.adjusted(2, 2, -2, -2).intersected(canvas.viewport()->rect());
}

/// Mean RGB of the viewport over the pixels that show the raster.
std::optional<std::array<double, 3>> meanOfMapInView(MapCanvas& canvas) {
    const QImage img = canvas.viewport()->grab().toImage();
    const QRect r = mapRectInView(canvas);
    if (r.isEmpty()) return std::nullopt;
    std::array<double, 3> sum{};
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            const QColor c = img.pixelColor(x, y);
            sum[0] += c.red();
            sum[1] += c.green();
            sum[2] += c.blue();
        }
    const double n = double(r.width()) * double(r.height());
    return std::array<double, 3>{sum[0] / n, sum[1] / n, sum[2] / n};
}

bool near(QColor c, int r, int g, int b, int tol) {
    return std::abs(c.red() - r) <= tol && std::abs(c.green() - g) <= tol &&
           std::abs(c.blue() - b) <= tol;
}

QColor centrePixel(MapCanvas& canvas) {
    const QImage img = canvas.viewport()->grab().toImage();
    return img.pixelColor(canvas.viewport()->width() / 2, canvas.viewport()->height() / 2);
}

/// Zooms so that one raster pixel covers `k` screen pixels and centres raster pixel (px, py).
void showPixel(MapCanvas& canvas, int px, int py, double k) {
    const QPointF c(canvas.viewport()->width() / 2.0, canvas.viewport()->height() / 2.0);
    canvas.zoomBy(k / canvas.transform().m11(), c);
    canvas.centreOn(QPointF(px + 0.5, py + 0.5));
}

struct Builder {
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<map::MapBuilder> builder;
};

Builder makeBuilder(const QString& raster_path, const QStringList& layers,
                    std::optional<double> cell) {
    Builder b;
    b.raster = std::make_unique<offroad::geo::GeoRaster>(raster_path.toStdString());
    b.builder = std::make_unique<map::MapBuilder>(*b.raster, cell);
    offroad::common::Diagnostics d;
    for (const QString& layer : layers)
        b.builder->add_layer({layer.toStdString(), std::nullopt, std::nullopt}, d);
    b.builder->build();
    return b;
}

/// A cell well inside a building: its 7x7 neighbourhood is all obstacle; nullopt if none.
std::optional<QPoint> buildingCell(const map::MapBuilder& builder) {
    const auto& m = builder.map();
    for (int r = 3; r + 3 < m.height(); r += 2)
        for (int c = 3; c + 3 < m.width(); c += 2) {
            if (m.at(c, r) != map::CellClass::obstacle) continue;
            bool all = true;
            for (int dr = -3; dr <= 3 && all; ++dr)
                for (int dc = -3; dc <= 3 && all; ++dc)
                    all = m.at(c + dc, r + dr) == map::CellClass::obstacle;
            if (all) return QPoint(c, r);
        }
    return std::nullopt;
}

/// Scene (raster pixel) position of a cell centre.
QPointF cellCentreInScene(const map::MapBuilder& builder, QPoint cell) {
    const auto& frame = builder.frame();
    const auto pl = frame.grid().grid_to_planning(cell.x() + 0.5, cell.y() + 0.5);
    const auto px = frame.planning_to_pixel(pl.x, pl.y);
    return px ? QPointF(px->x, px->y) : QPointF(-1, -1);
}

}  // namespace

class TestCanvas : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void overviewCacheBuiltWithoutTouchingSource();
    void opensDemoMapAndRendersItsPixels();
    void opensSwellendamAndRoundTrips();
    void wheelZoomKeepsPointUnderCursor();
    void keyboardAndDragNavigate();
    void toolGetsEventsFirst();
    void brokenFileKeepsPreviousRaster();
    void featureLayersPerClassToggle();
    void classOverlayColoursBuildingCell();
    void classOverlayDrawsBridgesGatesAndBarriers();
    void scaleBarAndMetresPerPixel();
    void greyPaletteAndNodataRasters();
    void bandLayoutsBeyondBandOne();
    void backgroundJobsRunOffTheGuiThreadInOrder();
    void backgroundJobsDropClearedJobsAndGoneReceivers();

  private:
    QTemporaryDir cache_;
};

void TestCanvas::initTestCase() {
    QVERIFY(cache_.isValid());
    qputenv("OFFROAD_CACHE_DIR", cache_.path().toUtf8());
}

void TestCanvas::overviewCacheBuiltWithoutTouchingSource() {
    const QString path = demoRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("demo map not built: " + path));
    const QFileInfo before(path);
    const QStringList dir_before = QDir(before.absolutePath()).entryList(QDir::Files);
    MapCanvas canvas;
    canvas.resize(640, 480);
    canvas.show();
    QSignalSpy progress(&canvas, &MapCanvas::backgroundProgress);
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(!canvas.overviewsBuilding(), 60000);
    const QString vrt = canvas.overviewCachePath();
    QVERIFY2(!vrt.isEmpty(), "no overview cache was built for a raster without overviews");
    QVERIFY2(vrt.startsWith(cache_.path()), qPrintable(vrt));
    QVERIFY(QFileInfo::exists(vrt));
    QVERIFY(QFileInfo::exists(vrt + ".ovr"));
    QVERIFY(!progress.isEmpty());
    QCOMPARE(progress.last().at(0).toInt(), 100);
    {
        std::unique_ptr<GDALDataset> ds(
            GDALDataset::Open(vrt.toUtf8().constData(), GDAL_OF_RASTER | GDAL_OF_READONLY));
        QVERIFY(ds);
        QVERIFY(ds->GetRasterBand(1)->GetOverviewCount() >= 2);
    }
    // The source and its directory are untouched.
    const QFileInfo after(path);
    QCOMPARE(after.size(), before.size());
    QCOMPARE(after.lastModified(), before.lastModified());
    QCOMPARE(QDir(before.absolutePath()).entryList(QDir::Files), dir_before);
    QVERIFY(settle(canvas));

    // A second canvas finds the cache at once.
    MapCanvas second;
    QVERIFY(second.openRaster(path, &error));
    QVERIFY(!second.overviewsBuilding());
    QCOMPARE(second.overviewCachePath(), vrt);
}

void TestCanvas::opensDemoMapAndRendersItsPixels() {
    const QString path = demoRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("demo map not built: " + path));
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    QVERIFY(canvas.hasRaster());
    QCOMPARE(canvas.rasterPath(), path);
    const offroad::geo::GeoRaster raster(path.toStdString());
    QCOMPARE(canvas.rasterSize(), QSize(raster.width(), raster.height()));

    // Fitted view: the map fills the view and is not blank.
    QVERIFY(settle(canvas));
    QVERIFY(canvas.firstCompleteFrameMs() >= 0);
    const QImage fit = canvas.viewport()->grab().toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < fit.height(); y += 7)
        for (int x = 0; x < fit.width(); x += 7) colours.insert(fit.pixel(x, y));
    QVERIFY2(colours.size() > 50, qPrintable(QString("only %1 colours").arg(colours.size())));

    // At 6 screen pixels per raster pixel the view centre shows that raster pixel's colour.
    for (const QPoint p : {QPoint(400, 300), QPoint(123, 987), QPoint(1500, 77)}) {
        showPixel(canvas, p.x(), p.y(), 6.0);
        QVERIFY(settle(canvas));
        const auto want = rasterPixel(path, p.x(), p.y());
        const QColor got = centrePixel(canvas);
        QVERIFY2(near(got, want[0], want[1], want[2], 2),
                 qPrintable(QString("pixel %1,%2: view %3,%4,%5 raster %6,%7,%8")
                                .arg(p.x())
                                .arg(p.y())
                                .arg(got.red())
                                .arg(got.green())
                                .arg(got.blue())
                                .arg(want[0])
                                .arg(want[1])
                                .arg(want[2])));
    }
    // Zoomed far out (coarse level) the colour is still about right: mean of the view vs raster.
    canvas.fitToMap();
    QVERIFY(settle(canvas));
    {
        const auto view_mean = meanOfMapInView(canvas);
        const auto raster_mean = rasterMean(path);
        QVERIFY(view_mean && raster_mean);
        for (std::size_t i = 0; i < 3; ++i)
            QVERIFY2(std::abs((*view_mean)[i] - (*raster_mean)[i]) < 8.0,
                     qPrintable(QString("channel %1: view mean %2, raster mean %3")
                                    .arg(i)
                                    .arg((*view_mean)[i])
                                    .arg((*raster_mean)[i])));
    }
    canvas.closeRaster();
    QVERIFY(!canvas.hasRaster());
    QCOMPARE(canvas.rasterSize(), QSize());
    QVERIFY(!canvas.sceneToLonLat(QPointF(1, 1)).has_value());
}

void TestCanvas::opensSwellendamAndRoundTrips() {
    const QString path = swellendamRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("shared data absent: " + path));
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    QCOMPARE(canvas.rasterSize(), QSize(1098, 3039));
    // Top-left corner of the GeoTIFF.
    const auto corner = canvas.sceneToLonLat(QPointF(0, 0));
    QVERIFY(corner);
    QVERIFY(std::abs(corner->x() - 20.498864782221741) < 1e-6);
    QVERIFY(std::abs(corner->y() - -33.998854091562201) < 1e-6);
    for (const QPointF s : {QPointF(10.5, 20.25), QPointF(549, 1519.5), QPointF(1090, 3000)}) {
        const auto ll = canvas.sceneToLonLat(s);
        QVERIFY(ll);
        const auto back = canvas.lonLatToScene(*ll);
        QVERIFY(back);
        QVERIFY(std::abs(back->x() - s.x()) < 1e-3 && std::abs(back->y() - s.y()) < 1e-3);
        const auto ll2 = canvas.sceneToLonLat(*back);
        QVERIFY(std::abs(ll2->x() - ll->x()) < 1e-6 && std::abs(ll2->y() - ll->y()) < 1e-6);
    }
    QVERIFY(settle(canvas));
    // RGBA raster: an opaque pixel's colour is shown.
    const QPoint p(549, 1519);
    const auto want = rasterPixel(path, p.x(), p.y());
    QCOMPARE(want[3], 255);
    showPixel(canvas, p.x(), p.y(), 5.0);
    QVERIFY(settle(canvas));
    const QColor got = centrePixel(canvas);
    QVERIFY2(near(got, want[0], want[1], want[2], 2),
             qPrintable(QString("view %1,%2,%3 raster %4,%5,%6")
                            .arg(got.red())
                            .arg(got.green())
                            .arg(got.blue())
                            .arg(want[0])
                            .arg(want[1])
                            .arg(want[2])));
}

void TestCanvas::wheelZoomKeepsPointUnderCursor() {
    const QString path = demoRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("demo map not built: " + path));
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    QSignalSpy changed(&canvas, &MapCanvas::viewChanged);
    for (const QPoint cursor : {QPoint(200, 150), QPoint(650, 480), QPoint(400, 300)}) {
        for (const int delta : {120, 120, 240, -120, -360}) {
            const QPointF before = canvas.mapToScene(cursor);
            const double k0 = canvas.transform().m11();
            QWheelEvent ev(QPointF(cursor), canvas.viewport()->mapToGlobal(QPointF(cursor)),
                           QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier,
                           Qt::NoScrollPhase, false);
            QApplication::sendEvent(canvas.viewport(), &ev);
            const double k1 = canvas.transform().m11();
            QVERIFY2(std::abs(k1 / k0 - std::pow(1.25, delta / 120.0)) < 1e-9, "zoom factor");
            const QPointF after = canvas.mapToScene(cursor);
            // Within one screen pixel per axis (scroll positions are whole pixels).
            const QPointF moved = (after - before) * k1;
            QVERIFY2(std::abs(moved.x()) <= 1.0 && std::abs(moved.y()) <= 1.0,
                     qPrintable(QString("moved %1,%2 px").arg(moved.x()).arg(moved.y())));
        }
    }
    QVERIFY(!changed.isEmpty());
}

void TestCanvas::keyboardAndDragNavigate() {
    const QString path = demoRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("demo map not built: " + path));
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    const QPoint c(400, 300);
    const double k0 = canvas.transform().m11();
    QTest::keyClick(&canvas, Qt::Key_Plus);
    QVERIFY(std::abs(canvas.transform().m11() / k0 - 1.25) < 1e-9);
    QTest::keyClick(&canvas, Qt::Key_Minus);
    QVERIFY(std::abs(canvas.transform().m11() / k0 - 1.0) < 1e-9);
    canvas.zoomBy(4.0, c);
    const QPointF before = canvas.mapToScene(c);
    QTest::keyClick(&canvas, Qt::Key_Right);
    QVERIFY(canvas.mapToScene(c).x() > before.x());
    QTest::keyClick(&canvas, Qt::Key_Left);
    QVERIFY(std::abs(canvas.mapToScene(c).x() - before.x()) < 1.0);

    // Drag with the left button: the grabbed scene point follows the cursor.
    QSignalSpy moved(&canvas, &MapCanvas::cursorMoved);
    const QPointF grabbed = canvas.mapToScene(QPoint(300, 300));
    QTest::mousePress(canvas.viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(300, 300));
    QMouseEvent move(QEvent::MouseMove, QPointF(360, 340),
                     canvas.viewport()->mapToGlobal(QPointF(360, 340)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas.viewport(), &move);
    QTest::mouseRelease(canvas.viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(360, 340));
    QVERIFY(QLineF(canvas.mapToScene(QPoint(360, 340)), grabbed).length() *
                canvas.transform().m11() <=
            1.0);
    QVERIFY(!moved.isEmpty());

    canvas.fitToMap();
    const QRectF shown = canvas.mapToScene(canvas.viewport()->rect()).boundingRect();
    QVERIFY(
        shown.contains(QRectF(QPointF(0, 0), QSizeF(canvas.rasterSize())).adjusted(1, 1, -1, -1)));
}

namespace {
class RecordingTool : public offroad::mapview::CanvasTool {
  public:
    int presses = 0;
    QPointF last;
    bool consume = true;
    bool mousePress(MapCanvas&, QMouseEvent*, QPointF scene_pos) override {
        ++presses;
        last = scene_pos;
        return consume;
    }
    bool mouseMove(MapCanvas&, QMouseEvent*, QPointF) override { return consume; }
    bool mouseRelease(MapCanvas&, QMouseEvent*, QPointF) override { return consume; }
};
}  // namespace

void TestCanvas::toolGetsEventsFirst() {
    const QString path = demoRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("demo map not built: " + path));
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    RecordingTool tool;
    canvas.setTool(&tool);
    QCOMPARE(canvas.tool(), &tool);
    const QTransform t0 = canvas.viewportTransform();
    QTest::mousePress(canvas.viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
    QMouseEvent move(QEvent::MouseMove, QPointF(200, 200),
                     canvas.viewport()->mapToGlobal(QPointF(200, 200)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas.viewport(), &move);
    QTest::mouseRelease(canvas.viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(200, 200));
    QCOMPARE(tool.presses, 1);
    QVERIFY(QLineF(tool.last, canvas.mapToScene(QPoint(100, 100))).length() < 1.0);
    QCOMPARE(canvas.viewportTransform(), t0);  // consumed: no pan
    tool.consume = false;
    QTest::mousePress(canvas.viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
    QApplication::sendEvent(canvas.viewport(), &move);
    QTest::mouseRelease(canvas.viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(200, 200));
    QVERIFY(canvas.viewportTransform() != t0);  // not consumed: the canvas panned
    canvas.setTool(nullptr);
}

void TestCanvas::brokenFileKeepsPreviousRaster() {
    const QString path = demoRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("demo map not built: " + path));
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    const QSize size = canvas.rasterSize();
    QTemporaryDir tmp;
    const QString garbage = tmp.filePath("garbage.tif");
    {
        QFile f(garbage);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a TIFF file at all\n");
    }
    const QString truncated = tmp.filePath("truncated.tif");
    {
        QFile src(path);
        QVERIFY(src.open(QIODevice::ReadOnly));
        QFile f(truncated);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(src.read(300));
    }
    const QString missing = tmp.filePath("missing.tif");
    for (const QString& bad : {garbage, truncated, missing, tmp.path()}) {
        error.clear();
        QVERIFY2(!canvas.openRaster(bad, &error), qPrintable(bad));
        QVERIFY2(error.contains(QFileInfo(bad).fileName()), qPrintable(error));
        QVERIFY2(!error.contains('\n'), qPrintable(error));
        QVERIFY(canvas.hasRaster());
        QCOMPARE(canvas.rasterPath(), path);
        QCOMPARE(canvas.rasterSize(), size);
    }
    QVERIFY(!canvas.openRaster(missing, nullptr));  // no error pointer: still no crash
    QVERIFY(settle(canvas));
}

void TestCanvas::featureLayersPerClassToggle() {
    QString raster = swellendamRaster();
    QStringList layers;
    std::optional<double> cell = 0.5;
    if (QFileInfo::exists(raster)) {
        for (const char* f : {"trails", "roads", "buildings", "water", "rivers"})
            layers << swellendamDir() + "/" + f + ".geojson";
    } else {
        raster = demoRaster();
        cell.reset();
        if (!QFileInfo::exists(raster)) QSKIP("neither Swellendam nor the demo map is available");
        for (const char* f : {"trails", "roads", "buildings", "water", "rivers", "trees"})
            layers << QStringLiteral(OFFROAD_DEMO_DIR) + "/" + f + ".geojson";
    }
    const Builder b = makeBuilder(raster, layers, cell);
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(raster, &error), qPrintable(error));
    QElapsedTimer t;
    t.start();
    canvas.setFeatures(*b.builder);
    qInfo("setFeatures: %zu features in %lld ms", b.builder->features().size(), t.elapsed());
    const auto counts = b.builder->feature_counts();
    int classes = 0;
    for (int i = 0; i < map::kFeatureClassCount; ++i) {
        const auto cls = static_cast<map::FeatureClass>(i);
        bool file_features = false;
        for (const auto& f : b.builder->features()) file_features |= f.cls == cls;
        QGraphicsItem* item = canvas.featureLayerItem(cls);
        QCOMPARE(item != nullptr, file_features);
        if (!item) continue;
        ++classes;
        QVERIFY(counts[std::size_t(i)] > 0);
        QVERIFY(item->scene() == canvas.scene());
        QCOMPARE(item->zValue() >= offroad::mapview::z::features &&
                     item->zValue() < offroad::mapview::z::user_areas,
                 true);
        QVERIFY(item->isVisible());
        QVERIFY(!item->boundingRect().isEmpty());
        // Inside the raster (scene = raster pixels), give or take features crossing the edge.
        QVERIFY(
            item->boundingRect().intersects(QRectF(QPointF(0, 0), QSizeF(canvas.rasterSize()))));
        canvas.setClassVisible(cls, false);
        QVERIFY(!item->isVisible());
        QVERIFY(!canvas.classVisible(cls));
        canvas.setClassVisible(cls, true);
        QVERIFY(item->isVisible());
        QVERIFY(canvas.classVisible(cls));
    }
    QVERIFY(classes >= 3);
    QVERIFY(canvas.featureLayerItem(map::FeatureClass::obstacle));
    QVERIFY(canvas.featureLayerItem(map::FeatureClass::trail));
    // The buildings are drawn: a building's centre gets the obstacle colour (fill over raster),
    // i.e. the layer's colour at the fill's alpha (90 of 255) over what is there without it.
    {
        const auto cell = buildingCell(*b.builder);
        QVERIFY2(cell, "no building cell found");
        const auto* buildings = dynamic_cast<const offroad::mapview::FeatureLayerItem*>(
            canvas.featureLayerItem(map::FeatureClass::obstacle));
        QVERIFY(buildings);
        const QColor fill = buildings->colour();
        const QPointF centre(canvas.viewport()->width() / 2.0, canvas.viewport()->height() / 2.0);
        canvas.zoomBy(8.0 / canvas.transform().m11(), centre);
        canvas.centreOn(cellCentreInScene(*b.builder, *cell));
        canvas.setClassVisible(map::FeatureClass::obstacle, false);
        QVERIFY(settle(canvas));
        const QColor under = centrePixel(canvas);
        canvas.setClassVisible(map::FeatureClass::obstacle, true);
        QVERIFY(settle(canvas));
        const QColor got = centrePixel(canvas);
        const double a = 90.0 / 255.0;
        const auto blend = [a](int over, int below) {
            return int(std::lround(a * over + (1.0 - a) * below));
        };
        QVERIFY2(near(got, blend(fill.red(), under.red()), blend(fill.green(), under.green()),
                      blend(fill.blue(), under.blue()), 4),
                 qPrintable(QString("building centre %1,%2,%3; under it %4,%5,%6; fill %7,%8,%9")
                                .arg(got.red())
                                .arg(got.green())
                                .arg(got.blue())
                                .arg(under.red())
                                .arg(under.green())
                                .arg(under.blue())
                                .arg(fill.red())
                                .arg(fill.green())
                                .arg(fill.blue())));
    }
    QVERIFY(settle(canvas));
    canvas.clearFeatures();
    for (int i = 0; i < map::kFeatureClassCount; ++i)
        QVERIFY(!canvas.featureLayerItem(static_cast<map::FeatureClass>(i)));
}

void TestCanvas::classOverlayDrawsBridgesGatesAndBarriers() {
    // A grey 400 x 400 m raster of 1 m pixels at the OSM scenes' corner
    // (tests/data/osm/make_osm.py).
    const QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString raster = dir.filePath("base.tif");
    {
        offroad::geo::ensure_gdal();
        GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        std::unique_ptr<GDALDataset> ds(
            gtiff->Create(raster.toUtf8().constData(), 400, 400, 1, GDT_Byte, nullptr));
        QVERIFY(ds);
        double gt[6] = {455000.0, 1.0, 0.0, 6234000.0, 0.0, -1.0};
        ds->SetGeoTransform(gt);
        OGRSpatialReference srs;
        srs.importFromEPSG(32734);
        ds->SetSpatialRef(&srs);
        ds->GetRasterBand(1)->Fill(128);
    }
    const QString osm = QStringLiteral(OFFROAD_TEST_DATA_DIR "/osm/");
    Builder b =
        makeBuilder(raster, {osm + "culvert_passage_levels.osm", osm + "barriers.osm"}, 0.6);
    const double cell = b.builder->map().cell_size_m();
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(raster, &error), qPrintable(error));
    canvas.setClassOverlay(*b.builder);
    const auto* overlay =
        dynamic_cast<const offroad::mapview::ClassOverlayItem*>(canvas.classOverlayItem());
    QVERIFY(overlay);
    // Item coordinates are grid cells: (u, v) local metres / cell.
    const auto has = [&](map::StructureKind k, double u, double v) {
        const auto* item = overlay->structureItem(k);
        return item != nullptr && item->path().contains(QPointF(u / cell, v / cell));
    };
    QVERIFY(has(map::StructureKind::bridge, 300.0, 200.0));   // the track bridge over the road
    QVERIFY(has(map::StructureKind::tunnel, 200.0, 275.0));   // the building passage
    QVERIFY(has(map::StructureKind::barrier, 200.0, 100.0));  // the bollard
    QVERIFY(has(map::StructureKind::barrier, 200.0, 200.0));  // the locked gate
    QVERIFY(has(map::StructureKind::gate, 200.0, 300.0));     // the open gate
    QVERIFY(!has(map::StructureKind::bridge, 100.0, 200.0));  // a junction at grade
    QVERIFY(!has(map::StructureKind::gate, 200.0, 100.0));
    QVERIFY(overlay->structureItem(map::StructureKind::level_crossing)->path().isEmpty());
    // On screen: the open gate in its colour over the track.
    canvas.setClassOverlayOpacity(1.0);
    const auto& frame = b.builder->frame();
    const auto pl = frame.grid().grid_to_planning(200.0 / cell, 300.0 / cell);
    const auto px = frame.planning_to_pixel(pl.x, pl.y);
    QVERIFY(px);
    canvas.zoomBy(8.0 / canvas.transform().m11(), QPointF(200, 150));
    canvas.centreOn(QPointF(px->x, px->y));
    QVERIFY(settle(canvas));
    const auto gate = map::structure_colour(map::StructureKind::gate);
    const QColor got = centrePixel(canvas);
    QVERIFY2(near(got, gate.r, gate.g, gate.b, 3),
             qPrintable(QString("gate %1,%2,%3").arg(got.red()).arg(got.green()).arg(got.blue())));
    // Hidden with the overlay.
    canvas.setClassOverlayVisible(false);
    QVERIFY(!overlay->structureItem(map::StructureKind::gate)->isVisible());
}

void TestCanvas::classOverlayColoursBuildingCell() {
    QString raster = swellendamRaster();
    QStringList layers;
    std::optional<double> cell = 0.5;
    if (QFileInfo::exists(raster)) {
        layers << swellendamDir() + "/buildings.geojson";
    } else {
        raster = demoRaster();
        cell.reset();
        if (!QFileInfo::exists(raster)) QSKIP("neither Swellendam nor the demo map is available");
        layers << QStringLiteral(OFFROAD_DEMO_DIR "/buildings.geojson");
    }
    Builder b = makeBuilder(raster, layers, cell);
    const auto& m = b.builder->map();
    // A cell well inside a building (its 7x7 neighbourhood is all obstacle).
    int bc = -1, br = -1;
    for (int r = 3; r + 3 < m.height() && bc < 0; r += 2) {
        for (int c = 3; c + 3 < m.width() && bc < 0; c += 2) {
            if (m.at(c, r) != map::CellClass::obstacle) continue;
            bool all = true;
            for (int dr = -3; dr <= 3 && all; ++dr)
                for (int dc = -3; dc <= 3 && all; ++dc)
                    all = m.at(c + dc, r + dr) == map::CellClass::obstacle;
            if (all) bc = c, br = r;
        }
    }
    QVERIFY2(bc >= 0, "no building cell found");
    const auto& frame = b.builder->frame();
    const auto to_scene = [&](double u, double v) {
        const auto pl = frame.grid().grid_to_planning(u, v);
        const auto px = frame.planning_to_pixel(pl.x, pl.y);
        return QPointF(px->x, px->y);
    };
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(raster, &error), qPrintable(error));
    canvas.setClassOverlay(*b.builder);
    QVERIFY(canvas.classOverlayItem());
    QVERIFY(canvas.classOverlayVisible());
    canvas.setClassOverlayOpacity(1.0);
    const QPointF building = to_scene(bc + 0.5, br + 0.5);
    const QPointF c(200, 150);
    canvas.zoomBy(12.0 / canvas.transform().m11(), c);
    canvas.centreOn(building);
    QVERIFY(settle(canvas));
    const auto obstacle = map::cell_colour(map::CellClass::obstacle);
    QColor got = centrePixel(canvas);
    QVERIFY2(
        near(got, obstacle.r, obstacle.g, obstacle.b, 3),
        qPrintable(QString("overlay %1,%2,%3").arg(got.red()).arg(got.green()).arg(got.blue())));
    // Half opacity blends with the raster; hidden shows the raster.
    canvas.setClassOverlayOpacity(0.5);
    QVERIFY(settle(canvas));
    const QColor half = centrePixel(canvas);
    QVERIFY(!near(half, obstacle.r, obstacle.g, obstacle.b, 3));
    canvas.setClassOverlayVisible(false);
    QVERIFY(!canvas.classOverlayItem()->isVisible());
    QVERIFY(settle(canvas));
    const QColor hidden = centrePixel(canvas);
    const QPoint px(int(building.x()), int(building.y()));
    const auto want = rasterPixel(raster, px.x(), px.y());
    QVERIFY2(near(hidden, want[0], want[1], want[2], 2),
             qPrintable(QString("hidden %1,%2,%3 raster %4,%5,%6")
                            .arg(hidden.red())
                            .arg(hidden.green())
                            .arg(hidden.blue())
                            .arg(want[0])
                            .arg(want[1])
                            .arg(want[2])));
    canvas.setClassOverlayVisible(true);
    canvas.setClassOverlayOpacity(1.0);

    // A restricted area over the building: updateClassOverlay shows it there.
    const double s = frame.grid().cell_size_m;
    const auto pl = frame.grid().grid_to_planning(bc + 0.5, br + 0.5);
    const offroad::geo::Ring ring{{pl.x - 2 * s, pl.y - 2 * s},
                                  {pl.x + 2 * s, pl.y - 2 * s},
                                  {pl.x + 2 * s, pl.y + 2 * s},
                                  {pl.x - 2 * s, pl.y + 2 * s}};
    b.builder->add_user_area(map::FeatureClass::restricted, {ring});
    QCOMPARE(m.at(bc, br), map::CellClass::restricted);
    canvas.updateClassOverlay(*b.builder, b.builder->last_update_window());
    QVERIFY(settle(canvas));
    got = centrePixel(canvas);
    const auto restricted = map::cell_colour(map::CellClass::restricted);
    QVERIFY2(
        near(got, restricted.r, restricted.g, restricted.b, 3),
        qPrintable(QString("updated %1,%2,%3").arg(got.red()).arg(got.green()).arg(got.blue())));
    // Zoomed out to the whole map the overlay still paints (downsampled tiles): pixels of the map
    // change when it is shown, towards the obstacle and keep-out colours (both red over green).
    canvas.fitToMap();
    canvas.setClassOverlayVisible(false);
    QVERIFY(settle(canvas));
    const QImage without = canvas.viewport()->grab().toImage();
    canvas.setClassOverlayVisible(true);
    QVERIFY(settle(canvas));
    const QImage with = canvas.viewport()->grab().toImage();
    const QRect in_view = mapRectInView(canvas);
    QVERIFY(!in_view.isEmpty());
    int changed = 0;
    double redness_with = 0.0, redness_without = 0.0;  // sums of red - green over changed pixels
    for (int y = in_view.top(); y <= in_view.bottom(); ++y)
        for (int x = in_view.left(); x <= in_view.right(); ++x) {
            const QColor a = with.pixelColor(x, y), b0 = without.pixelColor(x, y);
            if (a == b0) continue;
            ++changed;
            redness_with += a.red() - a.green();
            redness_without += b0.red() - b0.green();
        }
    QVERIFY2(changed >= 4, qPrintable(QString("%1 pixels changed by the overlay").arg(changed)));
    QVERIFY2(redness_with / changed > redness_without / changed + 40.0,
             qPrintable(QString("mean red-green %1 with the overlay, %2 without (%3 pixels)")
                            .arg(redness_with / changed)
                            .arg(redness_without / changed)
                            .arg(changed)));
}

void TestCanvas::scaleBarAndMetresPerPixel() {
    const QString path = swellendamRaster();
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("shared data absent: " + path));
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QCOMPARE(canvas.metresPerScreenPixel(), 0.0);
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    // 0.000025 deg of longitude at 34 S: about 2.31 m per raster pixel.
    const QPointF c(400, 300);
    canvas.zoomBy(1.0 / canvas.transform().m11(), c);
    QVERIFY2(std::abs(canvas.metresPerScreenPixel() - 2.31) < 0.05,
             qPrintable(QString::number(canvas.metresPerScreenPixel())));
    canvas.zoomBy(2.0, c);
    QVERIFY(std::abs(canvas.metresPerScreenPixel() - 2.31 / 2) < 0.03);
    QVERIFY(std::abs(canvas.scaleDenominator() - canvas.metresPerScreenPixel() * 96 / 0.0254) <
            1e-6);
    QVERIFY(settle(canvas));
    // The scale bar: black left half of the bar at the bottom-left corner, white right half.
    const QImage img = canvas.viewport()->grab().toImage();
    const int bar_y = canvas.viewport()->height() - 10 - 3;
    QVERIFY(near(img.pixelColor(13, bar_y), 0, 0, 0, 10));
    const double metres = offroad::mapview::niceScaleLength(150 * canvas.metresPerScreenPixel());
    const int len = int(std::lround(metres / canvas.metresPerScreenPixel()));
    QVERIFY(len > 40 && len <= 150);
    QVERIFY(near(img.pixelColor(10 + len - 3, bar_y), 255, 255, 255, 10));

    QCOMPARE(offroad::mapview::niceScaleLength(730.0), 500.0);
    QCOMPARE(offroad::mapview::niceScaleLength(199.0), 100.0);
    QCOMPARE(offroad::mapview::niceScaleLength(0.3), 0.2);
    QCOMPARE(offroad::mapview::niceScaleLength(0.0), 0.0);
    QCOMPARE(offroad::mapview::formatDistance(2000.0), QStringLiteral("2 km"));
    QCOMPARE(offroad::mapview::formatDistance(500.0), QStringLiteral("500 m"));
    QCOMPARE(offroad::mapview::formatDistance(1500.0), QStringLiteral("1.5 km"));
}

namespace {
bool io_ok = true;  ///< all RasterIO writes of the synthetic rasters succeeded

/// Writes a small georeferenced GeoTIFF (WGS 84, 1e-5 deg pixels) whose bands are filled by fill.
bool writeTiff(const QString& path, int w, int h, int bands, GDALDataType type,
               const std::function<void(GDALDataset&)>& fill) {
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    if (!drv) return false;
    std::unique_ptr<GDALDataset> ds(
        drv->Create(path.toUtf8().constData(), w, h, bands, type, nullptr));
    if (!ds) return false;
    double gt[6] = {20.0, 1e-5, 0, -34.0, 0, -1e-5};
    ds->SetGeoTransform(gt);
    ds->SetProjection(
        R"(GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433],AXIS["Latitude",NORTH],AXIS["Longitude",EAST],AUTHORITY["EPSG","4326"]])");
    fill(*ds);
    return true;
}

QColor pixelAt(MapCanvas& canvas, int px, int py) {
    showPixel(canvas, px, py, 8.0);
    settle(canvas);
    return centrePixel(canvas);
}
}  // namespace

void TestCanvas::greyPaletteAndNodataRasters() {
    offroad::geo::ensure_gdal();
    QTemporaryDir tmp;
    const int w = 600, h = 400;
    // 1-band grey with nodata 0: value = column % 200 + 20 (row 0..9: nodata).
    const QString grey = tmp.filePath("grey.tif");
    QVERIFY(writeTiff(grey, w, h, 1, GDT_Byte, [&](GDALDataset& ds) {
        std::vector<unsigned char> v(std::size_t(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                v[std::size_t(y) * w + x] = y < 10 ? 0 : std::uint8_t(x % 200 + 20);
        GDALRasterBand* b = ds.GetRasterBand(1);
        b->SetNoDataValue(0);
        io_ok &= (b->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Byte, 0, 0) == CE_None);
    }));
    // Palette: index = row / 100 -> red, green, blue, yellow.
    const QString pal = tmp.filePath("palette.tif");
    QVERIFY(writeTiff(pal, w, h, 1, GDT_Byte, [&](GDALDataset& ds) {
        GDALColorTable table;
        const GDALColorEntry e[4] = {
            {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
        for (int i = 0; i < 4; ++i) table.SetColorEntry(i, &e[i]);
        GDALRasterBand* b = ds.GetRasterBand(1);
        b->SetColorTable(&table);
        b->SetColorInterpretation(GCI_PaletteIndex);
        std::vector<unsigned char> v(std::size_t(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) v[std::size_t(y) * w + x] = std::uint8_t(y / 100);
        io_ok &= (b->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Byte, 0, 0) == CE_None);
    }));
    // UInt16 elevation-like band 1000..3000 along x: scaled to grey by its min/max.
    const QString u16 = tmp.filePath("u16.tif");
    QVERIFY(writeTiff(u16, w, h, 1, GDT_UInt16, [&](GDALDataset& ds) {
        std::vector<std::uint16_t> v(std::size_t(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                v[std::size_t(y) * w + x] = std::uint16_t(1000 + x * 2000 / (w - 1));
        io_ok &= (ds.GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_UInt16, 0,
                                                0) == CE_None);
    }));
    // RGBA: left half opaque orange, right half transparent.
    const QString rgba = tmp.filePath("rgba.tif");
    QVERIFY(writeTiff(rgba, w, h, 4, GDT_Byte, [&](GDALDataset& ds) {
        const std::array<int, 4> colour{250, 140, 20, 255};
        for (int b = 1; b <= 4; ++b) {
            std::vector<unsigned char> v(std::size_t(w) * h);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    v[std::size_t(y) * w + x] =
                        std::uint8_t(b == 4 ? (x < w / 2 ? 255 : 0) : colour[std::size_t(b - 1)]);
            ds.GetRasterBand(b)->SetColorInterpretation(
                b == 4 ? GCI_AlphaBand : GDALColorInterp(GCI_RedBand + b - 1));
            io_ok &= (ds.GetRasterBand(b)->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Byte,
                                                    0, 0) == CE_None);
        }
    }));

    QVERIFY(io_ok);
    MapCanvas canvas;
    canvas.resize(300, 200);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(grey, &error), qPrintable(error));
    QVERIFY(near(pixelAt(canvas, 50, 100), 70, 70, 70, 1));
    const QColor background = pixelAt(canvas, 50, 3);  // nodata: the canvas background shows
    QVERIFY2(!near(background, 20, 20, 20, 30) && !near(background, 0, 0, 0, 30),
             qPrintable(QString("%1,%2,%3")
                            .arg(background.red())
                            .arg(background.green())
                            .arg(background.blue())));
    QVERIFY2(canvas.openRaster(pal, &error), qPrintable(error));
    QVERIFY(near(pixelAt(canvas, 300, 50), 255, 0, 0, 1));
    QVERIFY(near(pixelAt(canvas, 300, 150), 0, 255, 0, 1));
    QVERIFY(near(pixelAt(canvas, 300, 350), 255, 255, 0, 1));
    QVERIFY2(canvas.openRaster(u16, &error), qPrintable(error));
    QVERIFY(pixelAt(canvas, 5, 200).red() < 10);
    QVERIFY(pixelAt(canvas, 595, 200).red() > 245);
    QVERIFY(std::abs(pixelAt(canvas, 300, 200).red() - 128) < 4);
    QVERIFY2(canvas.openRaster(rgba, &error), qPrintable(error));
    QVERIFY(near(pixelAt(canvas, 100, 200), 250, 140, 20, 1));
    QVERIFY(near(pixelAt(canvas, 500, 200), background.red(), background.green(), background.blue(),
                 1));
    // Zoomed out (coarse level from the overview cache) the same holds.
    canvas.fitToMap();
    QTRY_VERIFY_WITH_TIMEOUT(!canvas.overviewsBuilding(), 30000);
    QVERIFY(settle(canvas));
    const QImage fit = canvas.viewport()->grab().toImage();
    const QPointF left = canvas.mapFromScene(QPointF(100, 200));
    const QPointF right = canvas.mapFromScene(QPointF(500, 200));
    QVERIFY(near(fit.pixelColor(left.toPoint()), 250, 140, 20, 2));
    QVERIFY(near(fit.pixelColor(right.toPoint()), background.red(), background.green(),
                 background.blue(), 2));
}

// Rasters whose first band is not what band-1 code assumed (issue 24): an alpha band in front of
// three bands of no stated colour, and RGB whose no-data differs by band.
void TestCanvas::bandLayoutsBeyondBandOne() {
    offroad::geo::ensure_gdal();
    QTemporaryDir tmp;
    const int w = 64, h = 64;
    // Band 1 alpha (transparent in the left half), bands 2-4 undefined: 200, 100, 50.
    const QString argb = tmp.filePath("argb.tif");
    QVERIFY(writeTiff(argb, w, h, 4, GDT_Byte, [&](GDALDataset& ds) {
        const std::array<int, 4> value{0, 200, 100, 50};
        for (int b = 1; b <= 4; ++b) {
            std::vector<unsigned char> v(std::size_t(w) * h);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    v[std::size_t(y) * w + x] =
                        std::uint8_t(b == 1 ? (x < w / 2 ? 0 : 255) : value[std::size_t(b - 1)]);
            ds.GetRasterBand(b)->SetColorInterpretation(b == 1 ? GCI_AlphaBand : GCI_Undefined);
            io_ok &= (ds.GetRasterBand(b)->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Byte,
                                                    0, 0) == CE_None);
        }
    }));
    // RGB, no data 0 in each band: red 0 in the top half (green and blue are not), all three 0
    // in the bottom-right quarter.
    const QString nodata = tmp.filePath("nodata.tif");
    QVERIFY(writeTiff(nodata, w, h, 3, GDT_Byte, [&](GDALDataset& ds) {
        for (int b = 1; b <= 3; ++b) {
            std::vector<unsigned char> v(std::size_t(w) * h);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const bool none = y >= h / 2 && x >= w / 2;
                    const bool red_none = b == 1 && y < h / 2;
                    v[std::size_t(y) * w + x] = std::uint8_t(none || red_none ? 0 : 90);
                }
            ds.GetRasterBand(b)->SetColorInterpretation(GDALColorInterp(GCI_RedBand + b - 1));
            ds.GetRasterBand(b)->SetNoDataValue(0);
            io_ok &= (ds.GetRasterBand(b)->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Byte,
                                                    0, 0) == CE_None);
        }
    }));
    QVERIFY(io_ok);
    QString error;
    const auto a = offroad::mapview::RasterSource::open(argb, &error);
    QVERIFY2(a, qPrintable(error));
    QCOMPARE(a->layout().alpha_band, 1);
    QCOMPARE(a->layout().colour_bands, (std::array<int, 3>{2, 3, 4}));
    const QImage at = a->readTile({0, 0, 0}).convertToFormat(QImage::Format_ARGB32);
    QVERIFY(!at.isNull());
    QCOMPARE(qAlpha(at.pixel(10, 10)), 0);
    QCOMPARE(at.pixel(50, 10), qRgba(200, 100, 50, 255));

    const auto n = offroad::mapview::RasterSource::open(nodata, &error);
    QVERIFY2(n, qPrintable(error));
    QVERIFY(n->layout().use_mask);
    const QImage nt = n->readTile({0, 0, 0}).convertToFormat(QImage::Format_ARGB32);
    QVERIFY(!nt.isNull());
    QCOMPARE(nt.pixel(10, 10), qRgba(0, 90, 90, 255));   // red has no data, green and blue have
    QCOMPARE(nt.pixel(10, 50), qRgba(90, 90, 90, 255));  // all three have data
    QCOMPARE(qAlpha(nt.pixel(50, 50)), 0);               // none has
}

void TestCanvas::backgroundJobsRunOffTheGuiThreadInOrder() {
    QObject receiver;
    offroad::mapview::BackgroundJobs jobs(&receiver, 1);
    QThread* const gui = QThread::currentThread();
    constexpr int kJobs = 5;
    std::vector<QThread*> work_threads(kJobs, nullptr);  // slot i: written by job i, read after
    std::vector<int> posted;
    std::vector<int> done;
    bool done_on_gui = true;
    bool posted_first = true;  // each job's post arrives before its done call
    for (int i = 0; i < kJobs; ++i) {
        jobs.run(
            [&, i] {
                work_threads[std::size_t(i)] = QThread::currentThread();
                jobs.post([&posted, i] { posted.push_back(i); });
            },
            [&, i] {
                done_on_gui = done_on_gui && QThread::currentThread() == gui;
                posted_first = posted_first && posted.size() == std::size_t(i) + 1;
                done.push_back(i);
            });
    }
    QVERIFY(done.empty());  // done calls come through the event loop, never inside run
    QTRY_COMPARE(done.size(), std::size_t{kJobs});
    QCOMPARE(done, (std::vector<int>{0, 1, 2, 3, 4}));
    QCOMPARE(posted, done);
    QVERIFY(done_on_gui);
    QVERIFY(posted_first);
    for (QThread* t : work_threads) {
        QVERIFY(t != nullptr);
        QVERIFY(t != gui);
    }
}

void TestCanvas::backgroundJobsDropClearedJobsAndGoneReceivers() {
    auto receiver = std::make_unique<QObject>();
    offroad::mapview::BackgroundJobs jobs(receiver.get(), 1);
    std::atomic<bool> started{false};
    std::atomic<bool> release{false};
    std::atomic<int> worked{0};
    int done = 0;
    const auto wait_for = [](const std::atomic<bool>& flag) {
        while (!flag.load()) QThread::msleep(1);  // no event processing: no delivery meanwhile
    };
    // The one thread is busy with the first job while three more queue up behind it.
    jobs.run(
        [&] {
            started = true;
            wait_for(release);
            ++worked;
        },
        [&] { ++done; });
    wait_for(started);
    for (int i = 0; i < 3; ++i) jobs.run([&] { ++worked; }, [&] { ++done; });
    jobs.clear();  // drops the three, not the running one
    release = true;
    jobs.clearAndWait();
    QCOMPARE(worked.load(), 1);
    QTRY_COMPARE(done, 1);
    QTest::qWait(50);
    QCOMPARE(done, 1);

    // Jobs queued after a clear run (the pool tasks left by the dropped jobs find nothing).
    jobs.run([&] { ++worked; }, [&] { ++done; });
    QTRY_COMPARE(done, 2);
    QCOMPARE(worked.load(), 2);

    // A job whose receiver is gone by the time its done call would run: dropped.
    std::atomic<bool> finished{false};
    jobs.run(
        [&] {
            ++worked;
            finished = true;
        },
        [&] { ++done; });
    wait_for(finished);
    jobs.clearAndWait();
    receiver.reset();
    QTest::qWait(50);
    QCOMPARE(worked.load(), 3);
    QCOMPARE(done, 2);
}

QTEST_MAIN(TestCanvas)
#include "test_canvas.moc"
