#include "gui/commands.hpp"

#include <QCoreApplication>

namespace offroad::gui {

namespace {
QString kindName(map::FeatureClass k) {
    return k == map::FeatureClass::passable ? QCoreApplication::translate("Commands", "passable area")
                                            : QCoreApplication::translate("Commands", "keep-out area");
}
}  // namespace

AddAreaCommand::AddAreaCommand(Session& session, UserArea area, QUndoCommand* parent)
    : QUndoCommand(parent), session_(session), id_(session.newAreaId()), area_(std::move(area)) {
    setText(QCoreApplication::translate("Commands", "Draw %1").arg(kindName(area_.kind)));
}
void AddAreaCommand::redo() { session_.insertArea(id_, area_); }
void AddAreaCommand::undo() { session_.removeArea(id_); }

RemoveAreaCommand::RemoveAreaCommand(Session& session, AreaId id, QUndoCommand* parent)
    : QUndoCommand(parent), session_(session), id_(id) {
    if (auto it = session.areas().find(id); it != session.areas().end()) area_ = it->second;
    setText(QCoreApplication::translate("Commands", "Delete %1").arg(kindName(area_.kind)));
}
void RemoveAreaCommand::redo() { session_.removeArea(id_); }
void RemoveAreaCommand::undo() { session_.insertArea(id_, area_); }

EditAreaCommand::EditAreaCommand(Session& session, AreaId id, geo::Ring before_m, geo::Ring after_m,
                                 const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), session_(session), id_(id), before_(std::move(before_m)),
      after_(std::move(after_m)) {}
void EditAreaCommand::redo() { session_.setAreaRing(id_, after_); }
void EditAreaCommand::undo() { session_.setAreaRing(id_, before_); }

SetPoseCommand::SetPoseCommand(Session& session, PoseRole role, std::optional<planner::Pose> after,
                               QUndoCommand* parent)
    : QUndoCommand(parent), session_(session), role_(role), before_(session.pose(role)),
      after_(std::move(after)) {
    setText(role == PoseRole::start ? QCoreApplication::translate("Commands", "Set start")
                                    : QCoreApplication::translate("Commands", "Set goal"));
}
void SetPoseCommand::redo() { session_.setPose(role_, after_); }
void SetPoseCommand::undo() { session_.setPose(role_, before_); }

}  // namespace offroad::gui
