// Qt Test of widgets/gui/project_file: project files written from a Session and read back
// (raster, layers, areas, poses), bad project files and poses rejected, and the demo map's
// example poses from pairs.csv (good and malformed lines). No window: a Session on the demo map.

#include <cmath>
#include <memory>
#include <optional>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "gui/project_file.hpp"
#include "gui/session.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "support/gui_support.hpp"

using namespace offroad;

namespace {

QString demoDir() {
    return QStringLiteral(OFFROAD_DEMO_DIR);
}

bool writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

double distance(geo::XY a, geo::XY b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

class TestProjectFile : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        guitest::isolateSettings();
        geo::ensure_gdal();
        if (!QDir(demoDir()).exists("base.tif")) QSKIP("demo map not built");
        raster_ =
            std::make_unique<geo::GeoRaster>(QDir(demoDir()).filePath("base.tif").toStdString());
        frame_ = std::make_unique<geo::PlanningFrame>(
            geo::PlanningFrame::for_raster(*raster_, std::nullopt));
    }

    void poseJsonRoundTripsAndRejectsBadValues() {
        const geo::XY centre = frame_->grid().grid_to_planning(frame_->grid().width / 2.0,
                                                               frame_->grid().height / 2.0);
        const QJsonObject o = gui::poseJson(*frame_, planner::Pose{centre, 370.0 - 360.0});
        QVERIFY(o["lon"].isDouble() && o["lat"].isDouble());
        const auto back = gui::poseFromJson(*frame_, o);
        QVERIFY(back);
        QVERIFY2(distance(back->position_m, centre) < 1e-6,
                 qPrintable(QString::number(distance(back->position_m, centre))));
        QVERIFY(back->bearing_deg);
        QCOMPARE(*back->bearing_deg, 10.0);
        // No bearing: null, read back as none; a bearing out of range is normalised.
        const QJsonObject none = gui::poseJson(*frame_, planner::Pose{centre, std::nullopt});
        QVERIFY(none["bearing_deg"].isNull());
        QVERIFY(!gui::poseFromJson(*frame_, none)->bearing_deg);
        QJsonObject wrapped = o;
        wrapped["bearing_deg"] = -90.0;
        QCOMPARE(*gui::poseFromJson(*frame_, wrapped)->bearing_deg, 270.0);
        // Not an object, lon or lat missing or not a number: no pose.
        QVERIFY(!gui::poseFromJson(*frame_, QJsonValue(3.0)));
        QVERIFY(!gui::poseFromJson(*frame_, QJsonValue()));
        QJsonObject no_lat = o;
        no_lat.remove("lat");
        QVERIFY(!gui::poseFromJson(*frame_, no_lat));
        QJsonObject text_lon = o;
        text_lon["lon"] = "20.5";
        QVERIFY(!gui::poseFromJson(*frame_, text_lon));
    }

    void sessionProjectWritesAndReadsBack() {
        gui::Session s;
        QVERIFY(!gui::projectJson(s));  // no map: nothing to save
        const QDir demo(demoDir());
        s.openMap(
            demo.filePath("base.tif"),
            {gui::LayerSpec{demo.filePath("trails.geojson"), std::nullopt},
             gui::LayerSpec{demo.filePath("buildings.geojson"), map::FeatureClass::obstacle}});
        QVERIFY(s.waitIdle(60000));
        QVERIFY(s.hasMap());
        const auto& grid = s.frame()->grid();
        const geo::XY c = grid.grid_to_planning(grid.width / 2.0, grid.height / 2.0);
        const gui::UserArea keep_out{
            map::FeatureClass::restricted,
            {{c.x, c.y}, {c.x + 20, c.y}, {c.x + 20, c.y + 20}, {c.x, c.y + 20}}};
        const gui::UserArea passable{map::FeatureClass::passable,
                                     {{c.x - 30, c.y}, {c.x - 10, c.y}, {c.x - 10, c.y + 15}}};
        s.insertArea(s.newAreaId(), keep_out);
        s.insertArea(s.newAreaId(), passable);
        s.setPose(gui::PoseRole::start, planner::Pose{{c.x - 50, c.y - 40}, 45.0});
        s.setPose(gui::PoseRole::goal, planner::Pose{{c.x + 60, c.y + 70}, std::nullopt});
        QVERIFY(s.waitIdle(60000));

        const auto json = gui::projectJson(s);
        QVERIFY(json);
        QCOMPARE((*json)["format"].toString(), QStringLiteral("offroad-planner-project"));
        QCOMPARE((*json)["version"].toInt(), 1);
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString path = tmp.filePath("p.offroad");
        QVERIFY(gui::writeProject(*json, path));
        QVERIFY(!gui::writeProject(*json, tmp.filePath("no/such/dir/p.offroad")));

        gui::ProjectReadError err = gui::ProjectReadError::unreadable;
        const auto read = gui::readProject(path, &err);
        QVERIFY(read);
        QCOMPARE(err, gui::ProjectReadError::none);
        QCOMPARE(read->raster, demo.filePath("base.tif"));
        QCOMPARE(read->layers.size(), 2);
        QCOMPARE(read->layers[0].path, demo.filePath("trails.geojson"));
        QVERIFY(!read->layers[0].forced_class);  // "auto"
        QVERIFY(read->layers[1].forced_class ==
                std::optional<map::FeatureClass>(map::FeatureClass::obstacle));

        const gui::ProjectEdits edits = gui::projectEdits(read->json, *s.frame());
        QCOMPARE(edits.areas.size(), std::size_t{2});
        const auto& areas = s.areas();
        std::size_t i = 0;
        for (const auto& [id, a] : areas) {  // written in id order
            const gui::UserArea& got = edits.areas[i++];
            QCOMPARE(got.kind, a.kind);
            QCOMPARE(got.ring_m.size(), a.ring_m.size());
            for (std::size_t k = 0; k < a.ring_m.size(); ++k)
                QVERIFY(distance(got.ring_m[k], a.ring_m[k]) < 1e-6);
        }
        QVERIFY(edits.start && edits.goal);
        QVERIFY(distance(edits.start->position_m, s.pose(gui::PoseRole::start)->position_m) < 1e-6);
        QVERIFY(std::abs(*edits.start->bearing_deg - 45.0) < 1e-9);
        QVERIFY(distance(edits.goal->position_m, s.pose(gui::PoseRole::goal)->position_m) < 1e-6);
        QVERIFY(!edits.goal->bearing_deg);
    }

    void badProjectFilesAreRejected() {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        gui::ProjectReadError err = gui::ProjectReadError::none;
        QVERIFY(!gui::readProject(tmp.filePath("missing.offroad"), &err));
        QCOMPARE(err, gui::ProjectReadError::unreadable);
        QVERIFY(!gui::readProject(tmp.path(), &err));  // a directory
        QCOMPARE(err, gui::ProjectReadError::unreadable);
        const QString garbage = tmp.filePath("garbage.offroad");
        QVERIFY(writeText(garbage, "{ not json"));
        QVERIFY(!gui::readProject(garbage, &err));
        QCOMPARE(err, gui::ProjectReadError::not_a_project);
        const QString other = tmp.filePath("other.offroad");
        QVERIFY(writeText(other, R"({"format": "something-else", "raster": "x.tif"})"));
        QVERIFY(!gui::readProject(other, &err));
        QCOMPARE(err, gui::ProjectReadError::not_a_project);
        QVERIFY(!gui::readProject(other));  // no error pointer: no crash

        // Relative paths resolve against the project's directory.
        const QString rel = tmp.filePath("rel.offroad");
        QVERIFY(writeText(rel, R"({"format": "offroad-planner-project", "raster": "maps/base.tif",
                                   "layers": [{"path": "l/trails.geojson", "class": "water"},
                                              {"path": "/abs/x.geojson", "class": "auto"}]})"));
        const auto p = gui::readProject(rel, &err);
        QVERIFY(p);
        QCOMPARE(p->raster, QDir(tmp.path()).absoluteFilePath("maps/base.tif"));
        QCOMPARE(p->layers.size(), 2);
        QCOMPARE(p->layers[0].path, QDir(tmp.path()).absoluteFilePath("l/trails.geojson"));
        QVERIFY(p->layers[0].forced_class ==
                std::optional<map::FeatureClass>(map::FeatureClass::water));
        QCOMPARE(p->layers[1].path, QStringLiteral("/abs/x.geojson"));
        QVERIFY(!p->layers[1].forced_class);
    }

    void projectEditsDropRingsThatAreNotAreas() {
        const geo::XY c = frame_->grid().grid_to_planning(frame_->grid().width / 2.0,
                                                          frame_->grid().height / 2.0);
        auto lonlat = [&](double dx, double dy) {
            const auto ll = frame_->planning_to_wgs84(c.x + dx, c.y + dy);
            return QJsonArray{ll->x, ll->y};
        };
        QJsonObject o;
        o["areas"] = QJsonArray{
            QJsonObject{{"class", "passable"},
                        {"ring_lonlat", QJsonArray{lonlat(0, 0), lonlat(10, 0), lonlat(0, 10)}}},
            QJsonObject{{"class", "anything"},
                        {"ring_lonlat", QJsonArray{lonlat(0, 0), lonlat(10, 0), lonlat(0, 10)}}},
            QJsonObject{{"class", "restricted"},
                        {"ring_lonlat", QJsonArray{lonlat(0, 0), lonlat(10, 0)}}},
            QJsonObject{{"class", "restricted"}}};
        o["start"] = QJsonObject{{"lon", "x"}, {"lat", 1.0}};
        const gui::ProjectEdits e = gui::projectEdits(o, *frame_);
        QCOMPARE(e.areas.size(), std::size_t{2});  // the 2-point ring and the one without a ring go
        QCOMPARE(e.areas[0].kind, map::FeatureClass::passable);
        QCOMPARE(e.areas[1].kind, map::FeatureClass::restricted);  // any other class: keep-out
        QVERIFY(distance(e.areas[0].ring_m[1], {c.x + 10, c.y}) < 1e-6);
        QVERIFY(!e.start);
        QVERIFY(!e.goal);
    }

    void demoPosesFromPairsCsv() {
        const auto demo = gui::readDemoPoses(QDir(demoDir()).filePath("pairs.csv"), *frame_);
        QVERIFY(demo && demo->start && demo->goal);
        QVERIFY(demo->start->bearing_deg && demo->goal->bearing_deg);
        // Both on the map.
        const auto& g = frame_->grid();
        for (const auto& p : {demo->start->position_m, demo->goal->position_m}) {
            const auto q = g.planning_to_grid(p.x, p.y);
            QVERIFY(q.x >= 0 && q.y >= 0 && q.x < g.width && q.y < g.height);
        }

        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString csv = tmp.filePath("pairs.csv");
        const auto ll =
            frame_->planning_to_wgs84(demo->start->position_m.x, demo->start->position_m.y);
        const QByteArray line =
            QByteArray::number(ll->x, 'f', 8) + "," + QByteArray::number(ll->y, 'f', 8);
        QVERIFY(writeText(csv, "header\n" + line + ",-30," + line + ",none\nignored\n"));
        const auto p = gui::readDemoPoses(csv, *frame_);
        QVERIFY(p && p->start && p->goal);
        QCOMPARE(*p->start->bearing_deg, 330.0);
        QVERIFY(!p->goal->bearing_deg);  // not a number: no bearing
        QVERIFY(distance(p->start->position_m, demo->start->position_m) < 1e-3);
        // Only the first data line counts; it needs 6 fields.
        QVERIFY(writeText(csv, "header\n" + line + ",10," + line + "\n"));
        QVERIFY(!gui::readDemoPoses(csv, *frame_));
        QVERIFY(writeText(csv, "header\n"));
        QVERIFY(!gui::readDemoPoses(csv, *frame_));
        QVERIFY(!gui::readDemoPoses(tmp.filePath("missing.csv"), *frame_));
    }

  private:
    std::unique_ptr<geo::GeoRaster> raster_;
    std::unique_ptr<geo::PlanningFrame> frame_;
};

QTEST_MAIN(TestProjectFile)
#include "test_project_file.moc"
