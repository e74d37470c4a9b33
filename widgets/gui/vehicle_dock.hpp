#pragma once
// VehicleDock: the "Vehicle & planner" dock — every parameter the CLI takes (vehicle model and
// dimensions with the resulting minimum turning radius, clearance, comfort clearance, trails,
// trail method, search, off-road cost, cell size, time limit, drivable stage and smoothing
// weights) and the ground profile (preset, objective, slope limit, speed per ground class), with
// units and tooltips.

#include <array>

#include <QWidget>

#include "gui/planner_settings.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QTableWidget;

namespace offroad::gui {

class VehicleDock : public QWidget {
    Q_OBJECT
  public:
    explicit VehicleDock(QWidget* parent = nullptr);
    void setSettings(const PlannerSettings& settings);  ///< shows them (no signal)
    PlannerSettings settings() const;
    /// The profile editor's fields (tests edit them as a user would).
    QComboBox* presetBox() const { return preset_; }
    QComboBox* objectiveBox() const { return objective_; }
    QDoubleSpinBox* maxSlopeBox() const { return max_slope_; }
    /// The km/h field of a cell class in the speed table (nullptr for a class without a speed).
    QDoubleSpinBox* speedBox(map::CellClass c) const;
    /// The cell classes of the speed table, in its order.
    static const std::array<map::CellClass, 10>& speedClasses();

  signals:
    void settingsEdited(const offroad::gui::PlannerSettings& settings);

  private:
    // The dock's group boxes, each with its fields (the constructor stacks them).
    QGroupBox* buildVehicleBox();
    QGroupBox* buildPlannerBox();
    QGroupBox* buildDrivableBox();
    QGroupBox* buildProfileBox();
    /// Shows a profile in the profile editor's fields (no signal).
    void showProfile(const terrain::VehicleProfile& profile);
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
    QComboBox* preset_ = nullptr;
    QComboBox* objective_ = nullptr;
    QDoubleSpinBox* max_slope_ = nullptr;
    QTableWidget* speeds_ = nullptr;
    std::array<QDoubleSpinBox*, 10> speed_boxes_{};
    QLabel* preset_state_ = nullptr;
    terrain::VehicleProfile
        profile_;  ///< what the fields do not show (grade function) comes from it
    bool updating_ = false;
};

}  // namespace offroad::gui
