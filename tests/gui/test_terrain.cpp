// Qt Test of terrain in the desktop app: a synthetic ramp DEM (GeoTIFF in WGS 84 written here over
// the demo map, rising 10 % from the demo's start towards its goal) added by File ▸ Add Elevation
// → hillshade item shown and hidden by its toggle; the slope overlay and the class overlay's steep
// cells for a low slope limit and none for a high one; a plan's report climbs and the elevation
// profile has one point per sample; hovering the profile puts the map marker at the matching
// route point; the profile editor's values reach PlannerParams, QSettings and a project file;
// DEM files told from map rasters, a DEM dropped on the window, a bad DEM refused in one line.

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "gui/autosave.hpp"
#include "gui/files.hpp"
#include "gui/layers_dock.hpp"
#include "gui/main_window.hpp"
#include "gui/profile_plot.hpp"
#include "gui/project_file.hpp"
#include "gui/route_dock.hpp"
#include "gui/scene_geo.hpp"
#include "gui/scene_overlay.hpp"
#include "gui/vehicle_dock.hpp"
#include "map/class_overlay.hpp"
#include "map/map_canvas.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using guitest::waitFor;

namespace {

constexpr double kGrade = 0.10;  // rise per metre along start -> goal

struct GdalClose {
    void operator()(GDALDataset* d) const { GDALClose(d); }
};

/// A WGS 84 GeoTIFF covering the demo map with a margin: elevation 100 m + kGrade x the distance
/// along the demo's start -> goal direction (planning metres through the map's frame).
bool writeRampDem(const QString& path, const geo::PlanningFrame& frame, geo::XY start,
                  geo::XY goal) {
    const double west = 20.4946, north = -33.9963, step = 0.00002;  // ~2 m pixels
    const int w = 540, h = 500;                                     // to 20.5054, -34.0063
    const double len = std::hypot(goal.x - start.x, goal.y - start.y);
    const geo::XY u{(goal.x - start.x) / len, (goal.y - start.y) / len};
    std::vector<float> z(std::size_t(w) * std::size_t(h));
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const auto p =
                frame.wgs84_to_planning(west + (c + 0.5) * step, north - (r + 0.5) * step);
            if (!p) return false;
            const double s = (p->x - start.x) * u.x + (p->y - start.y) * u.y;
            z[std::size_t(r) * std::size_t(w) + std::size_t(c)] = float(100.0 + kGrade * s);
        }
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    std::unique_ptr<GDALDataset, GdalClose> ds(
        drv->Create(path.toUtf8().constData(), w, h, 1, GDT_Float32, nullptr));
    if (!ds) return false;
    double gt[6] = {west, step, 0, north, 0, -step};
    ds->SetGeoTransform(gt);
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    ds->SetSpatialRef(&wgs84);
    return ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, z.data(), w, h, GDT_Float32, 0, 0,
                                          nullptr) == CE_None;
}

/// A byte raster without a CRS: neither a DEM nor usable as one.
bool writeBadRaster(const QString& path) {
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    std::unique_ptr<GDALDataset, GdalClose> ds(
        drv->Create(path.toUtf8().constData(), 16, 16, 1, GDT_Byte, nullptr));
    return ds != nullptr;
}

/// A WGS 84 GeoTIFF over the demo map (1e-4 degree pixels, 20.4946..20.5056, -33.9963..-34.0063)
/// of `bands` bands of `type`, pixel (c, r) of band b holding value(b, c, r); band
/// interpretations as given.
bool writeBands(const QString& path, int bands, GDALDataType type,
                const std::vector<GDALColorInterp>& interp,
                const std::function<double(int, int, int)>& value) {
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    std::unique_ptr<GDALDataset, GdalClose> ds(
        drv->Create(path.toUtf8().constData(), 110, 100, bands, type, nullptr));
    if (!ds) return false;
    double gt[6] = {20.4946, 1e-4, 0, -33.9963, 0, -1e-4};
    ds->SetGeoTransform(gt);
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    ds->SetSpatialRef(&wgs84);
    for (int b = 1; b <= bands; ++b) {
        if (std::size_t(b) <= interp.size())
            ds->GetRasterBand(b)->SetColorInterpretation(interp[std::size_t(b - 1)]);
        std::vector<double> v(110 * 100);
        for (int r = 0; r < 100; ++r)
            for (int c = 0; c < 110; ++c) v[std::size_t(r * 110 + c)] = value(b, c, r);
        if (ds->GetRasterBand(b)->RasterIO(GF_Write, 0, 0, 110, 100, v.data(), 110, 100,
                                           GDT_Float64, 0, 0, nullptr) != CE_None)
            return false;
    }
    return true;
}

/// Cells of a class in the class overlay's copy, on every 4th row and column.
int overlayCells(const mapview::MapCanvas& canvas, map::CellClass cls) {
    const auto* item = dynamic_cast<const mapview::ClassOverlayItem*>(canvas.classOverlayItem());
    if (!item) return -1;
    int n = 0;
    for (int r = 0; r < item->gridHeight(); r += 4)
        for (int c = 0; c < item->gridWidth(); c += 4)
            n += item->cellAt(c, r) == static_cast<std::uint8_t>(cls) ? 1 : 0;
    return n;
}

bool settle(gui::MainWindow& w, int timeout_ms = 120000) {
    return waitFor([&] { return w.session().waitIdle(10); }, timeout_ms);
}

/// Sets the slope limit in the Vehicle dock as a user would (the field, then Enter).
void setSlopeLimit(gui::MainWindow& w, double deg) {
    QDoubleSpinBox* box = w.vehicleDock().maxSlopeBox();
    box->setValue(deg);
}

}  // namespace

class TestTerrain : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        guitest::isolateSettings();
        geo::ensure_gdal();
        QVERIFY(tmp_.isValid());
    }

    void demFilesAreToldFromMapRasters() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QVERIFY(makeDem(*w));
        QCOMPARE(gui::fileKind(dem_), gui::FileKind::dem);
        QVERIFY(gui::isDemRaster(dem_));
        // The demo's RGB orthophoto is a map raster, a byte raster without a CRS too.
        QCOMPARE(gui::fileKind(QDir(OFFROAD_DEMO_DIR).filePath("base.tif")), gui::FileKind::raster);
        const QString bad = tmp_.filePath("bad.tif");
        QVERIFY(writeBadRaster(bad));
        QCOMPARE(gui::fileKind(bad), gui::FileKind::raster);
        QVERIFY(!gui::isDemRaster(bad));
        QCOMPARE(gui::fileKind(tmp_.filePath("N42E001.hgt")), gui::FileKind::dem);
        // Band layouts: a DEM with an alpha band after it is a DEM (Terrain::load reads it); a
        // 3-band Float32 image, a palette and a band after an alpha band are not.
        const QString with_alpha = tmp_.filePath("dem_alpha.tif");
        QVERIFY(writeBands(with_alpha, 2, GDT_Float32, {GCI_GrayIndex, GCI_AlphaBand},
                           [](int b, int, int) { return b == 1 ? 300.0 : 255.0; }));
        QVERIFY(gui::isDemRaster(with_alpha));
        const QString three = tmp_.filePath("three_float.tif");
        QVERIFY(writeBands(three, 3, GDT_Float32, {}, [](int, int, int) { return 300.0; }));
        QVERIFY(!gui::isDemRaster(three));
        const QString alpha_first = tmp_.filePath("alpha_first.tif");
        QVERIFY(writeBands(alpha_first, 2, GDT_Float32, {GCI_AlphaBand, GCI_GrayIndex},
                           [](int, int, int) { return 300.0; }));
        QVERIFY(!gui::isDemRaster(alpha_first));
        const QString palette = tmp_.filePath("palette_u16.tif");
        QVERIFY(writeBands(palette, 1, GDT_UInt16, {GCI_PaletteIndex},
                           [](int, int, int) { return 3.0; }));
        QVERIFY(!gui::isDemRaster(palette));
    }

    // A colour image as land cover or elevation (issue 24: it crashed the app): File ▸ Add Land
    // Cover and Add Elevation show one line naming the file, and nothing changes: the previous
    // DEM and land cover stay, the map is not rebuilt, the document is not modified; the app
    // goes on working (a good land cover is added after).
    void multiBandLandCoverAndDemAreRefusedByBothMenusAndNothingChanges() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QVERIFY(makeDem(*w));
        w->addDem(dem_);
        QVERIFY(settle(*w));
        const auto terrain = w->session().terrain();
        QVERIFY2(terrain, qPrintable(w->lastError()));
        const QString good_lc = tmp_.filePath("lc_grass.tif");
        QVERIFY(
            writeBands(good_lc, 1, GDT_Byte, {}, [](int, int, int) { return 30.0; }));  // grassland
        w->addLandcover(good_lc);
        QVERIFY(settle(*w));
        QCOMPARE(w->session().terrainFiles().landcover, good_lc);
        w->autosave().setBaseline(gui::projectJson(w->session()));
        QVERIFY(!w->autosave().modified());
        const std::uint64_t revision = w->session().builder()->revision();

        const QString rgb_byte = tmp_.filePath("lc_rgb_byte.tif");
        QVERIFY(writeBands(rgb_byte, 3, GDT_Byte, {GCI_RedBand, GCI_GreenBand, GCI_BlueBand},
                           [](int b, int, int) { return 10.0 * b; }));
        const QString rgb_float = tmp_.filePath("rgb_float.tif");
        QVERIFY(
            writeBands(rgb_float, 3, GDT_Float32, {}, [](int b, int, int) { return 100.0 * b; }));
        struct Case {
            const char* action;
            QString file;
            const char* says;
        };
        const std::vector<Case> cases{
            {"actionAddLandcover", rgb_byte, "the land cover has 3 bands"},
            {"actionAddLandcover", rgb_float, "the land cover has 3 bands"},
            {"actionAddDem", rgb_float, "the DEM has 3 bands"}};
        for (const Case& c : cases) {
            auto answered = guitest::answerFileDialog({}, c.file);
            w->action(c.action)->trigger();
            QVERIFY(*answered);
            QVERIFY(settle(*w));
            QVERIFY2(w->lastError().contains(c.file) && w->lastError().contains(c.says),
                     qPrintable(w->lastError()));
            QVERIFY(!w->lastError().contains('\n'));
            QVERIFY(w->session().hasMap());
            QCOMPARE(w->session().terrainFiles().dem, dem_);
            QCOMPARE(w->session().terrainFiles().landcover, good_lc);
            QCOMPARE(w->session().terrain(), terrain);
            QVERIFY(w->canvas().hillshadeItem());
            QCOMPARE(w->session().builder()->revision(), revision);
            QVERIFY(!w->autosave().modified());
        }
        // Still working: another land cover is read and the map rebuilt with it.
        const QString forest = tmp_.filePath("lc_forest.tif");
        QVERIFY(writeBands(forest, 1, GDT_Byte, {}, [](int, int, int) { return 10.0; }));
        w->addLandcover(forest);
        QVERIFY(settle(*w));
        QCOMPARE(w->session().terrainFiles().landcover, forest);
        QVERIFY(w->session().builder()->revision() > revision);
        QVERIFY(w->autosave().modified());
    }

    void demAddedByTheMenuShowsAHillshadeItsToggleHides() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QVERIFY(makeDem(*w));
        QVERIFY(!w->canvas().hillshadeItem());  // no DEM yet
        auto answered = guitest::answerFileDialog({}, dem_);
        w->action("actionAddDem")->trigger();
        QVERIFY(*answered);
        QVERIFY(settle(*w));
        QVERIFY2(w->session().terrain(), qPrintable(w->lastError()));
        QCOMPARE(w->session().terrainFiles().dem, dem_);
        QGraphicsItem* shade = w->canvas().hillshadeItem();
        QVERIFY(shade);
        QVERIFY(shade->isVisible());
        QVERIFY(shade->boundingRect().width() > 100);
        // It lies over the map: its scene rectangle covers the raster.
        const QRectF on_scene = shade->sceneBoundingRect();
        QVERIFY2(on_scene.contains(QRectF(QPointF(0, 0), QSizeF(w->canvas().rasterSize()))),
                 qPrintable(QStringLiteral("%1,%2 %3x%4")
                                .arg(on_scene.x())
                                .arg(on_scene.y())
                                .arg(on_scene.width())
                                .arg(on_scene.height())));
        QVERIFY(shade->zValue() < mapview::z::features);
        w->layersDock().hillshadeToggle()->click();
        QVERIFY(!w->layersDock().hillshadeToggle()->isChecked());
        QVERIFY(!shade->isVisible());
        w->layersDock().hillshadeToggle()->click();
        QVERIFY(shade->isVisible());
        guitest::screenshot(*w, "terrain_hillshade");
    }

    void slopeOverlayMarksGroundOverTheLimit() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QVERIFY(makeDem(*w));
        w->addDem(dem_);
        QVERIFY(settle(*w));
        QVERIFY(w->canvas().slopeItem());
        // The ramp is 5.7° steep everywhere: a 3° limit marks all of it, 30° none.
        setSlopeLimit(*w, 3.0);
        QVERIFY(settle(*w));
        QCOMPARE(w->session().settings().profile.max_slope_deg, 3.0);
        const auto t = w->session().terrain();
        QVERIFY(t);
        const int pixels = t->width() * t->height();
        QVERIFY2(w->canvas().slopeMarkedPixels() > pixels * 9 / 10,
                 qPrintable(QString::number(w->canvas().slopeMarkedPixels())));
        const int steep_low = overlayCells(w->canvas(), map::CellClass::steep);
        QVERIFY2(steep_low > 1000, qPrintable(QString::number(steep_low)));
        setSlopeLimit(*w, 30.0);
        QVERIFY(settle(*w));
        QCOMPARE(w->canvas().slopeMarkedPixels(), 0);
        QCOMPARE(overlayCells(w->canvas(), map::CellClass::steep), 0);
        w->layersDock().slopeToggle()->click();
        QVERIFY(!w->canvas().slopeItem()->isVisible());
    }

    void planReportsClimbAndTheProfileFollowsOnTheMap() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QVERIFY(makeDem(*w));
        w->addDem(dem_);
        QVERIFY(settle(*w));
        setSlopeLimit(*w, 30.0);
        QVERIFY(settle(*w));
        QVERIFY(w->plan());
        QVERIFY(settle(*w));
        const auto& o = w->session().lastOutcome();
        QVERIFY(o);
        QVERIFY2(o->result.ok(), o->result.error.c_str());
        const auto& rep = o->result.report;
        QVERIFY(rep.has_elevation);
        // Start -> goal rises 10 % over ~360 m: some 36 m net climb.
        QVERIFY2(rep.climb_m > 20.0, qPrintable(QString::number(rep.climb_m)));
        QVERIFY(rep.eta_s > 0.0);
        int with_elevation = 0;
        for (const auto& s : rep.samples) with_elevation += s.elevation_m ? 1 : 0;
        QVERIFY(with_elevation > 100);
        QCOMPARE(w->profilePlot().pointCount(), with_elevation);
        QVERIFY(w->profilePlot().runCount() >= 1);
        // The Route dock shows the figures.
        QVERIFY(!w->routeDock().figure(QStringLiteral("ETA")).isEmpty());
        QCOMPARE(w->routeDock().figure(QStringLiteral("Climb")),
                 QStringLiteral("%1 m").arg(rep.climb_m, 0, 'f', 0));
        QVERIFY(!w->routeDock().figure(QStringLiteral("Max grade")).isEmpty());

        // Hover the chart at 40 % of the route: the map marker sits on the nearest sample.
        auto* view = w->profilePlot().chartView();
        auto* chart = view->chart();
        const double d = rep.samples.back().distance_m * 0.4;
        const auto nearest = [&](double dist) {
            const terrain::ProfileSample* best = nullptr;
            for (const auto& s : rep.samples)
                if (s.elevation_m &&
                    (!best || std::abs(s.distance_m - dist) < std::abs(best->distance_m - dist)))
                    best = &s;
            return best;
        };
        const auto* target = nearest(d);
        QVERIFY(target);
        const QPointF chart_pos = chart->mapToPosition(QPointF(d, *target->elevation_m),
                                                       w->profilePlot().elevationSeries());
        const QPoint vp = view->mapFromScene(chart->mapToScene(chart_pos));
        QMouseEvent move(QEvent::MouseMove, QPointF(vp), view->viewport()->mapToGlobal(QPointF(vp)),
                         Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view->viewport(), &move);
        const QGraphicsItem* marker = w->overlay().profileMarker();
        QVERIFY(marker);
        QVERIFY(marker->isVisible());
        const auto expected = gui::toScene(*w->session().frame(), target->position_m);
        QVERIFY(expected);
        // Within a screen pixel of the chart's resolution: one pixel of the chart is a few
        // metres of route, so allow that many samples either side.
        const double metres_per_px =
            rep.samples.back().distance_m / std::max(1.0, chart->plotArea().width());
        const auto* hovered =
            nearest(rep.samples[std::size_t(*w->profilePlot().hoveredSample())].distance_m);
        QVERIFY(std::abs(hovered->distance_m - d) <= metres_per_px + 1.0);
        const double px_m = w->session().frame()->raster_pixel_width_m();
        const QPointF off = marker->pos() - *expected;
        QVERIFY2(std::hypot(off.x(), off.y()) * px_m <= metres_per_px + 1.5,
                 qPrintable(QStringLiteral("marker %1 m from the route point")
                                .arg(std::hypot(off.x(), off.y()) * px_m)));
        QVERIFY(w->profilePlot().readout().contains(QStringLiteral("grade")));
        // It follows: further along, further along the route.
        const QPointF far_pos =
            chart->mapToPosition(QPointF(rep.samples.back().distance_m * 0.9, *target->elevation_m),
                                 w->profilePlot().elevationSeries());
        const QPoint vp2 = view->mapFromScene(chart->mapToScene(far_pos));
        QMouseEvent move2(QEvent::MouseMove, QPointF(vp2),
                          view->viewport()->mapToGlobal(QPointF(vp2)), Qt::NoButton, Qt::NoButton,
                          Qt::NoModifier);
        QApplication::sendEvent(view->viewport(), &move2);
        const auto* far_target = nearest(rep.samples.back().distance_m * 0.9);
        const auto far_expected = gui::toScene(*w->session().frame(), far_target->position_m);
        const QPointF off2 = marker->pos() - *far_expected;
        QVERIFY(std::hypot(off2.x(), off2.y()) * px_m <= metres_per_px + 1.5);
        QVERIFY(marker->pos() != *expected);
        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(view->viewport(), &leave);
        QVERIFY(!marker->isVisible());
        guitest::screenshot(*w, "terrain_profile");
    }

    void profileEditorReachesParamsSettingsAndProjects() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QVERIFY(makeDem(*w));
        w->addDem(dem_);
        QVERIFY(settle(*w));
        auto& dock = w->vehicleDock();
        // The preset by keyboard, as a user picks it: car4x4 -> tracked.
        QCOMPARE(dock.presetBox()->currentText(), QStringLiteral("car4x4"));
        dock.presetBox()->setFocus();
        QTest::keyClick(dock.presetBox(), Qt::Key_Down);
        QCOMPARE(dock.presetBox()->currentText(), QStringLiteral("tracked"));
        QCOMPARE(w->session().settings().profile, terrain::preset("tracked"));
        dock.speedBox(map::CellClass::forest)->setValue(3.5);
        dock.speedBox(map::CellClass::wetland)->setValue(0.0);  // impassable
        dock.maxSlopeBox()->setValue(17.0);
        dock.objectiveBox()->setCurrentIndex(
            dock.objectiveBox()->findData(static_cast<int>(terrain::Objective::length)));
        QVERIFY(settle(*w));
        const planner::PlannerParams params = w->session().settings().toParams();
        QCOMPARE(params.profile.speed_kmh_of(map::CellClass::forest), 3.5);
        QCOMPARE(params.profile.speed_kmh_of(map::CellClass::wetland), 0.0);
        QCOMPARE(params.profile.max_slope_deg, 17.0);
        QCOMPARE(params.profile.name, std::string("tracked"));
        QCOMPARE(params.objective, terrain::Objective::length);
        QCOMPARE(w->session().builder()->max_slope_deg(), 17.0);  // applied to the map
        const terrain::VehicleProfile edited = params.profile;
        // Saved with the settings.
        QCOMPARE(gui::PlannerSettings::load(QSettings()).profile, edited);
        QCOMPARE(gui::PlannerSettings::load(QSettings()).objective, terrain::Objective::length);

        // ... and in a project, which reads back DEM, profile and objective.
        const QString project = tmp_.filePath("terrain.offroad");
        QVERIFY(w->saveProject(project));
        const auto read = gui::readProject(project);
        QVERIFY(read);
        QCOMPARE(read->terrain.dem, dem_);
        QVERIFY2(read->profile, qPrintable(read->profile_error));
        QCOMPARE(*read->profile, edited);
        QCOMPARE(*read->objective, terrain::Objective::length);

        gui::PlannerSettings defaults = w->session().settings();
        defaults.profile = terrain::default_profile();
        defaults.objective = terrain::Objective::time;
        dock.setSettings(defaults);
        w->session().setSettings(defaults);
        w->session().setDem({});
        QVERIFY(settle(*w));
        QVERIFY(!w->session().terrain());
        QVERIFY(w->session().settings().profile != edited);

        w->openFiles({project});
        QVERIFY(settle(*w));
        QVERIFY(w->session().terrain());
        QVERIFY(w->canvas().hillshadeItem());
        QCOMPARE(w->session().settings().profile, edited);
        QCOMPARE(dock.settings().profile, edited);
        QCOMPARE(dock.speedBox(map::CellClass::forest)->value(), 3.5);
        QCOMPARE(w->session().settings().objective, terrain::Objective::length);
    }

    void demDroppedOnTheWindowAndABadOneRefused() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        QVERIFY(makeDem(*w));
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(dem_)});
        // What a drop delivers: drag enter, then the drop, on the map canvas.
        QWidget* target = w->canvas().viewport();
        const QPointF at(200, 200);
        QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(target, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(target, &drop);
        QVERIFY(drop.isAccepted());
        QVERIFY(settle(*w));
        QVERIFY2(w->session().terrain(), qPrintable(w->lastError()));
        QCOMPARE(w->session().rasterPath(), QDir(OFFROAD_DEMO_DIR).filePath("base.tif"));

        // A raster without a CRS as the DEM: one line, the map and its DEM stay.
        const QString bad = tmp_.filePath("bad.tif");
        QVERIFY(writeBadRaster(bad));
        w->addDem(bad);
        QVERIFY(settle(*w));
        QVERIFY(!w->lastError().isEmpty());
        QVERIFY(!w->lastError().contains('\n'));
        QVERIFY2(w->lastError().contains("bad.tif"), qPrintable(w->lastError()));
        QVERIFY(w->session().hasMap());
        QCOMPARE(w->session().terrainFiles().dem, dem_);
        QVERIFY(w->canvas().hillshadeItem());
    }

    // A DEM with an alpha band (its second band): the hillshade and the slope overlay cover only
    // where the alpha says there is data (the west half of the DEM's columns has alpha 0).
    void demWithAnAlphaBandShadesAndMarksOnlyWhereItHasData() {
        OFFROAD_OPEN_DEMO_WINDOW(w);
        const QString path = tmp_.filePath("ramp_alpha.tif");
        // 1 m per column eastwards over ~9 m pixels: about 6°; alpha 0 for columns < 55.
        QVERIFY(writeBands(
            path, 2, GDT_Float32, {GCI_GrayIndex, GCI_AlphaBand},
            [](int b, int c, int) { return b == 2 ? (c < 55 ? 0.0 : 255.0) : 100.0 + c; }));
        QVERIFY(gui::isDemRaster(path));
        w->addDem(path);
        QVERIFY(settle(*w));
        const auto t = w->session().terrain();
        QVERIFY2(t, qPrintable(w->lastError()));
        QVERIFY2(t->coverage() > 0.2 && t->coverage() < 0.8,
                 qPrintable(QString::number(t->coverage())));
        const QImage shade = w->session().hillshade();
        QVERIFY(!shade.isNull());
        // Opaque pixels only in the east: the west quarter is transparent, the east quarter not.
        int west_opaque = 0, east_opaque = 0;
        for (int y = 0; y < shade.height(); ++y) {
            for (int x = 0; x < shade.width() / 4; ++x)
                west_opaque += qAlpha(shade.pixel(x, y)) > 0;
            for (int x = shade.width() * 3 / 4; x < shade.width(); ++x)
                east_opaque += qAlpha(shade.pixel(x, y)) > 0;
        }
        QCOMPARE(west_opaque, 0);
        QVERIFY(east_opaque > shade.height() * shade.width() / 8);
        // Slope over 3° everywhere there is data: the overlay marks about the covered share.
        setSlopeLimit(*w, 3.0);
        QVERIFY(settle(*w));
        const int pixels = t->width() * t->height();
        const int marked = w->canvas().slopeMarkedPixels();
        QVERIFY2(marked > pixels / 5 && marked < pixels * 4 / 5,
                 qPrintable(QString::number(marked)));
        int known = 0;
        for (const float v : t->slope_raster()) known += std::isnan(v) ? 0 : 1;
        QVERIFY2(std::abs(marked - known) <= pixels / 50,
                 qPrintable(QStringLiteral("%1 marked, %2 with a slope").arg(marked).arg(known)));
    }

    void swellendamAreaEditTakesTheWindowUpdateAndEqualsAFreshLoad() {
        // Issue 27's acceptance in the app: Swellendam with its DEM and a land cover, a plan, a
        // keep-out area drawn across the route, a plan again: the Route dock's times show the
        // window update (grid_update, cost_field_update, trail_network_update), not a full
        // build, and the route is the one a fresh load of the saved project plans, bit for bit.
        const QDir data(QStringLiteral(OFFROAD_SHARED_DATA_DIR) + "/swellendam");
        if (!data.exists("ortho_3420B_wgs84.tif") || !data.exists("srtm_dem_wgs84.tif"))
            QSKIP(qPrintable("Swellendam data absent (" + data.absolutePath() + ")"));
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        QList<gui::LayerSpec> layers;
        for (const char* f : {"trails", "roads", "buildings", "water"})
            layers.push_back({data.absoluteFilePath(QString(f) + ".geojson"), std::nullopt});
        gui::MainWindow w;
        w.resize(1280, 800);
        w.show();
        // The defaults (other slots of this process change the settings they persist).
        w.session().setSettings(gui::PlannerSettings{});
        w.openMap(data.absoluteFilePath("ortho_3420B_wgs84.tif"), layers,
                  {data.absoluteFilePath("srtm_dem_wgs84.tif"), {}});
        QVERIFY(waitFor([&] { return w.session().hasMap() && w.session().waitIdle(10); }, 180000));
        auto& s = w.session();
        // Land cover in stripes of tree cover, shrubland and grassland (ESA codes 10, 20, 30),
        // 0.002 degrees (~200 m) wide, over the map: the off-road cost is not uniform.
        const auto& g = s.frame()->grid();
        const auto nw = s.frame()->planning_to_wgs84(g.origin_x, g.origin_y);
        const auto se = s.frame()->planning_to_wgs84(g.origin_x + g.width * g.cell_size_m,
                                                     g.origin_y - g.height * g.cell_size_m);
        QVERIFY(nw && se);
        const QString lc = tmp.filePath("landcover.tif");
        {
            const double step = 0.0005;
            const int cols = int(std::ceil((se->x - nw->x) / step)) + 4;
            const int rows = int(std::ceil((nw->y - se->y) / step)) + 4;
            GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
            std::unique_ptr<GDALDataset, GdalClose> ds(
                drv->Create(lc.toUtf8().constData(), cols, rows, 1, GDT_Byte, nullptr));
            QVERIFY(ds);
            double gt[6] = {nw->x - 2 * step, step, 0, nw->y + 2 * step, 0, -step};
            ds->SetGeoTransform(gt);
            OGRSpatialReference wgs84;
            wgs84.importFromEPSG(4326);
            ds->SetSpatialRef(&wgs84);
            std::vector<std::uint8_t> v(std::size_t(cols) * std::size_t(rows));
            for (int r = 0; r < rows; ++r)
                for (int c = 0; c < cols; ++c)
                    v[std::size_t(r) * std::size_t(cols) + std::size_t(c)] =
                        std::uint8_t(10 * (1 + (c / 4 + r / 4) % 3));
            QCOMPARE(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, cols, rows, v.data(), cols,
                                                    rows, GDT_Byte, 0, 0, nullptr),
                     CE_None);
        }
        w.addLandcover(lc);
        QVERIFY(settle(w));
        QCOMPARE(s.terrainFiles().landcover, lc);
        // Start and goal: free cells some 1.2 km apart across the middle of the map.
        const auto free_near = [&](double u, double v) -> std::optional<geo::XY> {
            for (int d = 0; d < 400; d += 4)
                for (const int dx : {-d, d}) {
                    const int c = int(u * g.width) + dx, r = int(v * g.height);
                    if (s.builder()->map().contains(c, r) &&
                        s.builder()->map().at(c, r) == map::CellClass::grass)
                        return g.grid_to_planning(c + 0.5, r + 0.5);
                }
            return std::nullopt;
        };
        const auto a = free_near(0.35, 0.5);
        QVERIFY(a);
        const double across = 1200.0 / (g.width * g.cell_size_m);
        const auto b = free_near(0.35 + across, 0.5);
        QVERIFY(b);
        s.setPose(gui::PoseRole::start, planner::Pose{*a, std::nullopt});
        s.setPose(gui::PoseRole::goal, planner::Pose{*b, std::nullopt});
        QVERIFY(w.plan());
        QVERIFY(settle(w));
        QVERIFY(s.lastOutcome());
        QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
        // The full build ran when the map loaded (Session::preparing), not in the first plan.
        QCOMPARE(w.routeDock().figure(QStringLiteral("Preparation")),
                 QStringLiteral("none (ready before the query)"));
        QVERIFY(w.routeDock().figure(QStringLiteral("Time clearance_grid")).isEmpty());
        // A 40 m keep-out square on the middle of the route.
        const auto line = s.lastOutcome()->result.route.polyline_m();
        const geo::XY mid = line[line.size() / 2];
        const double h = 20.0;
        s.insertArea(s.newAreaId(), {map::FeatureClass::restricted,
                                     {{mid.x - h, mid.y - h},
                                      {mid.x + h, mid.y - h},
                                      {mid.x + h, mid.y + h},
                                      {mid.x - h, mid.y + h}}});
        QVERIFY(w.plan());
        QVERIFY(settle(w));
        const auto edited = s.lastOutcome()->result;
        QVERIFY2(edited.ok(), edited.error.c_str());
        // The window update, not a full build: the Route dock's times say so.
        QVERIFY(!w.routeDock().figure(QStringLiteral("Time grid_update")).isEmpty());
        QVERIFY(!w.routeDock().figure(QStringLiteral("Time cost_field_update")).isEmpty());
        QVERIFY(!w.routeDock().figure(QStringLiteral("Time trail_network_update")).isEmpty());
        QVERIFY(w.routeDock().figure(QStringLiteral("Time clearance_grid")).isEmpty());
        QVERIFY(w.routeDock().figure(QStringLiteral("Time cost_field")).isEmpty());
        QVERIFY(w.routeDock().figure(QStringLiteral("Time trail_network")).isEmpty());
        qInfo(
            "after the edit: grid_update %s, cost_field_update %s, trail_network_update %s, "
            "passages %s",
            qPrintable(w.routeDock().figure(QStringLiteral("Time grid_update"))),
            qPrintable(w.routeDock().figure(QStringLiteral("Time cost_field_update"))),
            qPrintable(w.routeDock().figure(QStringLiteral("Time trail_network_update"))),
            qPrintable(w.routeDock().figure(QStringLiteral("Time passages"))));
        const auto edited_line = edited.route.polyline_m();
        for (const auto& p : edited_line)
            QVERIFY(!(std::abs(p.x - mid.x) < h && std::abs(p.y - mid.y) < h));
        // A fresh planner on the edited map plans the same route, bit for bit.
        {
            planner::Planner planner(*s.builder());
            const auto r = planner.plan(*s.pose(gui::PoseRole::start), *s.pose(gui::PoseRole::goal),
                                        s.settings().toParams());
            QVERIFY2(r.ok(), r.error.c_str());
            const auto l = r.route.polyline_m();
            QCOMPARE(l.size(), edited_line.size());
            for (std::size_t i = 0; i < l.size(); ++i)
                QVERIFY(l[i].x == edited_line[i].x && l[i].y == edited_line[i].y);
            QCOMPARE(r.report.eta_s, edited.report.eta_s);
        }
        // A fresh load of the saved project plans the same route.
        const QString project = tmp.filePath("edited.offroad");
        QVERIFY(w.saveProject(project));
        gui::MainWindow fresh;
        fresh.resize(1280, 800);
        fresh.show();
        fresh.session().setSettings(gui::PlannerSettings{});
        fresh.openFiles({project});
        QVERIFY(waitFor([&] { return fresh.session().hasMap() && fresh.session().waitIdle(10); },
                        180000));
        QCOMPARE(fresh.session().terrainFiles().landcover, lc);
        QCOMPARE(fresh.session().areas().size(), s.areas().size());
        // The project stores poses in WGS 84 degrees: their round trip moves them by ~1e-10 m.
        // Within 1 micrometre they are the same; given the edited session's exact poses, the
        // fresh load's plan must be the same route bit for bit.
        for (const auto role : {gui::PoseRole::start, gui::PoseRole::goal}) {
            const auto& p0 = s.pose(role)->position_m;
            const auto& p1 = fresh.session().pose(role)->position_m;
            QVERIFY(std::hypot(p1.x - p0.x, p1.y - p0.y) < 1e-6);
            fresh.session().setPose(role, s.pose(role));
        }
        QVERIFY(fresh.plan());
        QVERIFY(settle(fresh));
        const auto again = fresh.session().lastOutcome()->result;
        QVERIFY2(again.ok(), again.error.c_str());
        // Built afresh (when the project loaded: the preparation), not updated.
        QVERIFY(fresh.routeDock().figure(QStringLiteral("Time grid_update")).isEmpty());
        QCOMPARE(fresh.routeDock().figure(QStringLiteral("Preparation")),
                 QStringLiteral("none (ready before the query)"));
        const auto again_line = again.route.polyline_m();
        QCOMPARE(again_line.size(), edited_line.size());
        for (std::size_t i = 0; i < again_line.size(); ++i)
            QVERIFY2(
                again_line[i].x == edited_line[i].x && again_line[i].y == edited_line[i].y,
                qPrintable(
                    QStringLiteral("point %1 of %2: (%3, %4) after a fresh load, "
                                   "(%5, %6) after the edit; start (%7, %8) and (%9, %10)")
                        .arg(i)
                        .arg(again_line.size())
                        .arg(again_line[i].x, 0, 'g', 17)
                        .arg(again_line[i].y, 0, 'g', 17)
                        .arg(edited_line[i].x, 0, 'g', 17)
                        .arg(edited_line[i].y, 0, 'g', 17)
                        .arg(fresh.session().pose(gui::PoseRole::start)->position_m.x, 0, 'g', 17)
                        .arg(fresh.session().pose(gui::PoseRole::start)->position_m.y, 0, 'g', 17)
                        .arg(s.pose(gui::PoseRole::start)->position_m.x, 0, 'g', 17)
                        .arg(s.pose(gui::PoseRole::start)->position_m.y, 0, 'g', 17)));
        QCOMPARE(again.report.eta_s, edited.report.eta_s);
    }

  private:
    /// The ramp DEM over the demo window's map (written once).
    bool makeDem(gui::MainWindow& w) {
        if (!dem_.isEmpty()) return true;
        const auto* frame = w.session().frame();
        const auto& s = w.session().pose(gui::PoseRole::start);
        const auto& g = w.session().pose(gui::PoseRole::goal);
        if (!frame || !s || !g) return false;
        const QString path = tmp_.filePath("ramp_dem.tif");
        if (!writeRampDem(path, *frame, s->position_m, g->position_m)) return false;
        dem_ = path;
        return true;
    }

    QTemporaryDir tmp_;
    QString dem_;
};

QTEST_MAIN(TestTerrain)
#include "test_terrain.moc"
