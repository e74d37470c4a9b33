// Routes exported from the app at its default settings (automatic cell size, drivable stage and
// smoothing on) keep the clearance on the ground: Swellendam with its layers, 10 seeded pairs,
// every route written by the app's GeoJSON export and checked against the original vectors in
// strict mode (>= clearance - 0.1 m from buildings, dams and the park). Skipped when
// ../shared/data is absent.

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include "core/route_checker.hpp"
#include "gui/files.hpp"
#include "gui/session.hpp"
#include "offroad/planner/pair_sampler.hpp"
#include "offroad/search/occupancy.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

class TestGroundClearance : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { isolateSettings(); }

    void exportedRoutesKeepTheClearanceFromTheVectors() {
        const QDir data(QStringLiteral(OFFROAD_SHARED_DATA_DIR) + "/swellendam");
        if (!data.exists("ortho_3420B_wgs84.tif"))
            QSKIP(qPrintable("Swellendam data absent (" + data.absolutePath() +
                             "): the check needs ../shared/data"));
        gui::Session s;  // default settings, as a new user has them
        QVERIFY(!s.settings().cell_size_m);
        QVERIFY(s.settings().drivable && s.settings().smooth);
        QList<gui::LayerSpec> layers;
        for (const char* f : {"trails", "roads", "buildings", "water", "rivers", "protected_areas"})
            layers.append({data.absoluteFilePath(QString(f) + ".geojson"), std::nullopt});
        s.openMap(data.absoluteFilePath("ortho_3420B_wgs84.tif"), layers);
        QVERIFY(waitFor([&] { return s.hasMap() && s.waitIdle(10); }, 300000));
        // The automatic cell size for the default car: clearance 1.2 m / 2 (the raster is 2.31 m).
        QVERIFY(s.cellSize() != nullptr);
        QCOMPARE(s.frame()->grid().cell_size_m, 0.6);
        QVERIFY2(QString::fromStdString(s.cellSize()->reason).contains("clearance 1.2 m / 2"),
                 s.cellSize()->reason.c_str());
        const double clearance = s.settings().clearance_m();
        QCOMPARE(clearance, 1.2);

        const auto grid = search::OccupancyGrid::from_map(s.builder()->map(), clearance);
        const auto pairs = planner::sample_pairs(grid, s.frame()->grid(), 10, 1000.0, 1414, 4.33);
        QCOMPARE(pairs.size(), std::size_t{10});
        const std::string dir = data.absolutePath().toStdString();
        const test::VectorRouteChecker checker({{dir + "/buildings.geojson", 0.0, false},
                                                {dir + "/water.geojson", 0.0, false},
                                                {dir + "/protected_areas.geojson", 0.0, false}},
                                               {}, 32734);
        QTemporaryDir tmp;
        const double kmax =
            1.15 / s.settings().toParams().drivable_params.vehicle.min_turning_radius_m();
        int n = 0;
        for (const auto& pr : pairs) {
            s.setPose(gui::PoseRole::start, planner::Pose{pr.start_m, pr.start_bearing_deg});
            s.setPose(gui::PoseRole::goal, planner::Pose{pr.goal_m, pr.goal_bearing_deg});
            QString why;
            QVERIFY2(s.plan(&why), qPrintable(why));
            QVERIFY(s.waitIdle(120000));
            QVERIFY(s.lastOutcome());
            QVERIFY2(s.lastOutcome()->result.ok(), s.lastOutcome()->result.error.c_str());
            const QString path = tmp.filePath(QString("route_%1.geojson").arg(n++));
            const QString err = gui::exportRouteGeoJson(s, path);
            QVERIFY2(err.isEmpty(), qPrintable(err));
            const auto a = s.frame()->planning_to_wgs84(pr.start_m.x, pr.start_m.y);
            const auto b = s.frame()->planning_to_wgs84(pr.goal_m.x, pr.goal_m.y);
            QVERIFY(a && b);
            const std::string problem = checker.check(path.toStdString(), clearance, 0.1, a->x,
                                                      a->y, b->x, b->y, 1.0, kmax);
            QVERIFY2(problem.empty(),
                     qPrintable(QString("pair %1: %2").arg(n - 1).arg(problem.c_str())));
        }
        qInfo("%d routes exported at the app's defaults, all >= 1.1 m from the vectors", n);
    }
};

QTEST_MAIN(TestGroundClearance)
#include "test_ground_clearance.moc"
