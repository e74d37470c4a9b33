#include "gui/project_file.hpp"

#include <cmath>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>
#include <QStringList>
#include <QTextStream>

#include "gui/scene_geo.hpp"
#include "offroad/map/classes.hpp"

namespace offroad::gui {

QJsonObject poseJson(const geo::PlanningFrame& frame, const planner::Pose& p) {
    QJsonObject o;
    if (const auto ll = frame.planning_to_wgs84(p.position_m.x, p.position_m.y)) {
        o["lon"] = ll->x;
        o["lat"] = ll->y;
    }
    o["bearing_deg"] = p.bearing_deg ? QJsonValue(*p.bearing_deg) : QJsonValue();
    return o;
}

std::optional<planner::Pose> poseFromJson(const geo::PlanningFrame& frame, const QJsonValue& v) {
    if (!v.isObject()) return std::nullopt;
    const QJsonObject o = v.toObject();
    if (!o["lon"].isDouble() || !o["lat"].isDouble()) return std::nullopt;
    const auto p = frame.wgs84_to_planning(o["lon"].toDouble(), o["lat"].toDouble());
    if (!p) return std::nullopt;
    planner::Pose pose{*p, std::nullopt};
    if (o["bearing_deg"].isDouble())
        pose.bearing_deg = normaliseBearing(o["bearing_deg"].toDouble());
    return pose;
}

std::optional<QJsonObject> projectJson(const Session& session) {
    const auto* frame = session.frame();
    if (!frame) return std::nullopt;
    QJsonObject o;
    o["format"] = "offroad-planner-project";
    o["version"] = kProjectVersion;
    // Absolute paths: a file opened relative to the working directory reopens from anywhere.
    const auto absolute = [](const QString& p) { return QFileInfo(p).absoluteFilePath(); };
    o["raster"] = absolute(session.rasterPath());
    QJsonArray layers;
    for (const auto& l : session.layers()) {
        QJsonObject lo;
        lo["path"] = absolute(l.path);
        lo["class"] = l.forced_class
                          ? QString::fromStdString(std::string(map::to_string(*l.forced_class)))
                          : "auto";
        layers.append(lo);
    }
    o["layers"] = layers;
    const TerrainFiles files = session.terrainFiles();
    if (!files.dem.isEmpty()) o["dem"] = absolute(files.dem);
    if (!files.landcover.isEmpty()) o["landcover"] = absolute(files.landcover);
    o["profile"] =
        QJsonDocument::fromJson(profileJson(session.settings().profile).toUtf8()).object();
    o["objective"] = QString::fromUtf8(terrain::to_string(session.settings().objective));
    QJsonArray areas;
    for (const auto& [id, a] : session.areas()) {
        QJsonObject ao;
        ao["class"] = QString::fromStdString(std::string(map::to_string(a.kind)));
        QJsonArray ring;
        for (const auto& p : a.ring_m)
            if (const auto ll = frame->planning_to_wgs84(p.x, p.y))
                ring.append(QJsonArray{ll->x, ll->y});
        ao["ring_lonlat"] = ring;
        areas.append(ao);
    }
    o["areas"] = areas;
    if (const auto& s = session.pose(PoseRole::start)) o["start"] = poseJson(*frame, *s);
    if (const auto& g = session.pose(PoseRole::goal)) o["goal"] = poseJson(*frame, *g);
    return o;
}

bool writeProject(const QJsonObject& project, const QString& path) {
    const QByteArray bytes = QJsonDocument(project).toJson();
    QSaveFile f(path);
    // Unbuffered, so a short write (a full disk, a file size limit) shows here, where QSaveFile
    // would otherwise commit the part that was written.
    if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) return false;
    if (f.write(bytes) != bytes.size()) {
        f.cancelWriting();  // the temporary file goes, the old file stays
        return false;
    }
    return f.commit();
}

std::optional<ProjectFile> readProject(const QString& path, ProjectReadError* error,
                                       QString* message) {
    const auto fail = [&](ProjectReadError e, const QString& why) -> std::optional<ProjectFile> {
        if (error) *error = e;
        if (message) *message = path + ": " + why;
        return std::nullopt;
    };
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return fail(ProjectReadError::unreadable, "cannot be read");
    QJsonParseError perr;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &perr);
    const QJsonObject o = doc.object();
    if (perr.error != QJsonParseError::NoError ||
        o["format"].toString() != "offroad-planner-project")
        return fail(ProjectReadError::not_a_project, "not an offroad-planner project");
    // No "version": a version 1 file. Anything else must be a whole number >= 1.
    const QJsonValue ver = o["version"];
    const double version = ver.isUndefined() ? 1.0 : ver.toDouble(-1.0);
    if (version < 1.0 || version != std::floor(version))
        return fail(ProjectReadError::not_a_project,
                    QStringLiteral("\"version\" %1 is not a project format version")
                        .arg(ver.isDouble() ? QString::number(ver.toDouble())
                                            : QStringLiteral("(not a number)")));
    if (version > kProjectVersion)
        return fail(ProjectReadError::newer_version,
                    QStringLiteral("project format version %1 is newer than this "
                                   "offroad-planner reads (version %2); open it with a newer "
                                   "offroad-planner")
                        .arg(QString::number(version, 'f', 0))
                        .arg(kProjectVersion));
    const QDir base = QFileInfo(path).absoluteDir();
    auto resolve = [&](const QString& p) {
        return QDir::isAbsolutePath(p) ? p : base.absoluteFilePath(p);
    };
    ProjectFile out;
    for (const QJsonValue& v : o["layers"].toArray()) {
        const QJsonObject lo = v.toObject();
        LayerSpec spec{resolve(lo["path"].toString()), std::nullopt};
        spec.forced_class = map::feature_class_from_string(lo["class"].toString().toStdString());
        out.layers.append(spec);
    }
    out.raster = resolve(o["raster"].toString());
    if (o["dem"].isString()) out.terrain.dem = resolve(o["dem"].toString());
    if (o["landcover"].isString()) out.terrain.landcover = resolve(o["landcover"].toString());
    if (o["profile"].isObject())
        out.profile =
            profileFromJson(QString::fromUtf8(QJsonDocument(o["profile"].toObject()).toJson()),
                            path + ": profile", &out.profile_error);
    if (o["objective"] == "time") out.objective = terrain::Objective::time;
    if (o["objective"] == "length") out.objective = terrain::Objective::length;
    out.json = o;
    if (error) *error = ProjectReadError::none;
    if (message) message->clear();
    return out;
}

ProjectEdits projectEdits(const QJsonObject& o, const geo::PlanningFrame& frame) {
    ProjectEdits edits;
    for (const QJsonValue& v : o["areas"].toArray()) {
        const QJsonObject ao = v.toObject();
        UserArea a;
        a.kind = ao["class"].toString() == "passable" ? map::FeatureClass::passable
                                                      : map::FeatureClass::restricted;
        for (const QJsonValue& pv : ao["ring_lonlat"].toArray()) {
            const QJsonArray ll = pv.toArray();
            if (const auto p = frame.wgs84_to_planning(ll.at(0).toDouble(), ll.at(1).toDouble()))
                a.ring_m.push_back(*p);
        }
        if (a.ring_m.size() >= 3) edits.areas.push_back(std::move(a));
    }
    edits.start = poseFromJson(frame, o["start"]);
    edits.goal = poseFromJson(frame, o["goal"]);
    return edits;
}

std::optional<DemoPoses> readDemoPoses(const QString& pairs_csv, const geo::PlanningFrame& frame) {
    QFile f(pairs_csv);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return std::nullopt;
    QTextStream in(&f);
    in.readLine();
    const QStringList v = in.readLine().split(',');
    if (v.size() != 6) return std::nullopt;
    auto pose = [&](int i) -> std::optional<planner::Pose> {
        const auto p = frame.wgs84_to_planning(v[i].toDouble(), v[i + 1].toDouble());
        if (!p) return std::nullopt;
        planner::Pose pose{*p, std::nullopt};
        bool ok = false;
        const double b = v[i + 2].toDouble(&ok);
        if (ok) pose.bearing_deg = normaliseBearing(b);
        return pose;
    };
    return DemoPoses{pose(0), pose(3)};
}

}  // namespace offroad::gui
