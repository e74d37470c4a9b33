#pragma once
// VehicleDock: the "Vehicle & planner" dock — every parameter the CLI takes (vehicle model and
// dimensions with the resulting minimum turning radius, clearance, comfort clearance, trails,
// trail method, search, off-road cost, cell size, time limit, drivable stage and smoothing
// weights), with units and tooltips.

#include <QWidget>

#include "gui/planner_settings.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;

namespace offroad::gui {

class VehicleDock : public QWidget {
    Q_OBJECT
  public:
    explicit VehicleDock(QWidget* parent = nullptr);
    void setSettings(const PlannerSettings& settings);  ///< shows them (no signal)
    PlannerSettings settings() const;

  signals:
    void settingsEdited(const offroad::gui::PlannerSettings& settings);

  private:
    // The dock's group boxes, each with its fields (the constructor stacks them).
    QGroupBox* buildVehicleBox();
    QGroupBox* buildPlannerBox();
    QGroupBox* buildDrivableBox();
    /// Every field's change calls onEdited.
    void connectEdits();
    void onEdited();
    void updateDerived();

    QComboBox* model_ = nullptr;
    QDoubleSpinBox* wheelbase_ = nullptr;
    QDoubleSpinBox* steer_ = nullptr;
    QDoubleSpinBox* min_radius_ = nullptr;
    QDoubleSpinBox* width_ = nullptr;
    QDoubleSpinBox* margin_ = nullptr;
    QCheckBox* reverse_ = nullptr;
    QLabel* radius_label_ = nullptr;
    QCheckBox* clearance_auto_ = nullptr;
    QDoubleSpinBox* clearance_ = nullptr;
    QDoubleSpinBox* comfort_ = nullptr;
    QDoubleSpinBox* comfort_detour_ = nullptr;
    QCheckBox* trails_ = nullptr;
    QComboBox* trail_method_ = nullptr;
    QComboBox* search_ = nullptr;
    QDoubleSpinBox* offroad_cost_ = nullptr;
    QDoubleSpinBox* time_limit_ = nullptr;
    QCheckBox* cell_auto_ = nullptr;
    QDoubleSpinBox* cell_ = nullptr;
    QCheckBox* drivable_ = nullptr;
    QCheckBox* smooth_ = nullptr;
    QDoubleSpinBox* w_obstacle_ = nullptr;
    QDoubleSpinBox* w_curvature_ = nullptr;
    QDoubleSpinBox* w_smooth_ = nullptr;
    bool updating_ = false;
};

}  // namespace offroad::gui
