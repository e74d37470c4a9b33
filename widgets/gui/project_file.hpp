#pragma once
// Project files (*.offroad, JSON) and the demo map's example poses: reading and writing what a
// project holds — raster, layers, DEM and land cover, the vehicle profile and objective, user
// areas and start/goal poses in WGS 84 — without widgets.
// The window shows the messages; these functions only say what went wrong.

#include <optional>
#include <vector>

#include <QJsonObject>
#include <QList>
#include <QString>

#include "gui/session.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/planner/planner.hpp"

namespace offroad::gui {

/// The project format version written now. Version 1 is today's format (no change yet); files
/// without "version" are read as version 1, a higher version than this is refused.
inline constexpr int kProjectVersion = 1;

/// The project of a session with a map: format, version (kProjectVersion), raster (absolute path),
/// layers (path and class or "auto"), "dem" and "landcover" (paths, when set), "profile"
/// (terrain::to_json's object) and "objective" ("time"/"length"), areas (class and ring in lon/lat)
/// and the poses that are set; nullopt without a map.
std::optional<QJsonObject> projectJson(const Session& session);
/// Writes a project atomically (QSaveFile): the old file is replaced only once every byte is
/// written and synced; false (old file untouched) when it cannot be written completely.
bool writeProject(const QJsonObject& project, const QString& path);

/// A project file as read: its raster and layers (relative paths resolved against the file's
/// directory) and the whole JSON, whose areas and poses apply once the map is loaded.
struct ProjectFile {
    QString raster;
    QList<LayerSpec> layers;
    TerrainFiles terrain;
    std::optional<terrain::VehicleProfile> profile;  ///< when the project has a valid one
    std::optional<terrain::Objective> objective;
    QString profile_error;  ///< one line when its profile does not parse (the project still opens)
    QJsonObject json;
};
enum class ProjectReadError { none, unreadable, not_a_project, newer_version };
/// Reads a project; nullopt and *error (unreadable file, not JSON of the project format, or a
/// "version" above kProjectVersion) and *message, one line naming the file (and, for a newer
/// version, both versions).
std::optional<ProjectFile> readProject(const QString& path, ProjectReadError* error = nullptr,
                                       QString* message = nullptr);

/// The areas (rings of at least 3 points that project onto the frame) and poses of a project.
struct ProjectEdits {
    std::vector<UserArea> areas;
    std::optional<planner::Pose> start;
    std::optional<planner::Pose> goal;
};
ProjectEdits projectEdits(const QJsonObject& project, const geo::PlanningFrame& frame);

/// A pose as a project stores it: lon, lat (when the point projects) and bearing_deg (or null).
QJsonObject poseJson(const geo::PlanningFrame& frame, const planner::Pose& pose);
/// The pose of poseJson(); nullopt unless lon and lat are numbers that project onto the frame.
std::optional<planner::Pose> poseFromJson(const geo::PlanningFrame& frame, const QJsonValue& value);

/// The demo map's example start and goal: the first data line of pairs.csv
/// (start lon, lat, bearing, goal lon, lat, bearing; a bearing that is not a number means none).
struct DemoPoses {
    std::optional<planner::Pose> start;  ///< nullopt when the point does not project
    std::optional<planner::Pose> goal;
};
/// nullopt when the file cannot be read or its first data line has not 6 fields.
std::optional<DemoPoses> readDemoPoses(const QString& pairs_csv, const geo::PlanningFrame& frame);

}  // namespace offroad::gui
