#pragma once
// Undo commands of the desktop app: every edit of user areas and poses is one QUndoCommand on the
// Session's QUndoStack (a drag is pushed once, at release, so it is one step).

#include <optional>

#include <QUndoCommand>

#include "gui/session.hpp"

namespace offroad::gui {

/// Adds a keep-out or passable polygon.
class AddAreaCommand : public QUndoCommand {
public:
    AddAreaCommand(Session& session, UserArea area, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Session& session_;
    AreaId id_;
    UserArea area_;
};

/// Deletes a polygon.
class RemoveAreaCommand : public QUndoCommand {
public:
    RemoveAreaCommand(Session& session, AreaId id, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Session& session_;
    AreaId id_;
    UserArea area_;
};

/// Replaces a polygon's ring (vertex moved, inserted or deleted).
class EditAreaCommand : public QUndoCommand {
public:
    EditAreaCommand(Session& session, AreaId id, geo::Ring before_m, geo::Ring after_m,
                    const QString& text, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Session& session_;
    AreaId id_;
    geo::Ring before_;
    geo::Ring after_;
};

/// Sets (or clears) the start or goal pose.
class SetPoseCommand : public QUndoCommand {
public:
    SetPoseCommand(Session& session, PoseRole role, std::optional<planner::Pose> after,
                   QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Session& session_;
    PoseRole role_;
    std::optional<planner::Pose> before_;
    std::optional<planner::Pose> after_;
};

}  // namespace offroad::gui
