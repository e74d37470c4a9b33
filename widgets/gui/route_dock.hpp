#pragma once
// RouteDock: Plan/Cancel with per-stage progress, the one-line status or error, the route's
// figures (length, length per kind with the colour legend, the ground report — ETA, climb,
// descent, max grade and terrain slope, metres per ground class —, max curvature against the
// vehicle's limit, minimum clearance, CSD, time per stage) and numeric start/goal editing (lon,
// lat, bearing).

#include <optional>

#include <QIcon>
#include <QWidget>

#include "gui/session.hpp"

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace offroad::gui {

/// "1 h 05 min 12 s", "12 min 03 s", "45 s" ("—" for a negative or infinite time).
QString formatDuration(double seconds);

class RouteDock : public QWidget {
    Q_OBJECT
  public:
    RouteDock(Session& session, QWidget* parent = nullptr);

    QString statusText() const;
    QPushButton* planButton() const { return plan_; }
    QPushButton* cancelButton() const { return cancel_; }
    /// The figures table (tests read it).
    QTableWidget* figures() const { return figures_; }
    /// The figure of a row by its name ("ETA", "Climb", ...); empty when absent.
    QString figure(const QString& name) const;
    /// The tooltip of that row's value (empty when there is none).
    QString figureToolTip(const QString& name) const;

  public slots:
    void showError(const QString& message);
    void showStatus(const QString& message);

  signals:
    void planRequested();
    void cancelRequested();

  private:
    struct PoseEditor {
        QDoubleSpinBox* lon = nullptr;
        QDoubleSpinBox* lat = nullptr;
        QDoubleSpinBox* bearing = nullptr;
        QLabel* state = nullptr;  ///< "not placed" until the pose exists
        bool edited = false;
    };
    QWidget* makePoseEditor(PoseRole role);
    void commitPose(PoseRole role);
    void refreshPoses();
    void refreshResult();
    void addReportRows(const terrain::RouteReport& report, const terrain::VehicleProfile& profile);
    /// Appends a row of the figures table; returns its index.
    int addFigure(const QString& name, const QString& value, const QIcon& icon = {});
    /// The "Crossings" row: how many of each kind the route passes, each one with its distance
    /// from the start in the tooltip.
    void addCrossingsRow(const std::vector<map::RouteCrossing>& crossings);
    /// A crossing kind (map::RouteCrossing::kind) as the dock shows it.
    static QString crossingName(const std::string& kind);
    void onProgress(const QString& stage);

    Session& session_;
    QPushButton* plan_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QTableWidget* figures_ = nullptr;
    PoseEditor editors_[2];
    int eta_row_ = -1;
};

}  // namespace offroad::gui
