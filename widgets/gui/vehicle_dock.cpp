#include "gui/vehicle_dock.hpp"

#include <cmath>
#include <exception>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

namespace offroad::gui {

namespace {
QDoubleSpinBox* spin(double lo, double hi, double step, int decimals, const QString& suffix,
                     const QString& tip) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    if (!suffix.isEmpty()) s->setSuffix(" " + suffix);
    s->setToolTip(tip);
    s->setKeyboardTracking(false);  // one change per committed value, not per keystroke
    s->setAccelerated(true);
    return s;
}
}  // namespace

VehicleDock::VehicleDock(QWidget* parent) : QWidget(parent) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    scroll->setWidget(body);
    outer->addWidget(scroll);

    layout->addWidget(buildVehicleBox());
    layout->addWidget(buildProfileBox());
    layout->addWidget(buildPlannerBox());
    layout->addWidget(buildDrivableBox());
    auto* reset = new QPushButton(tr("Reset to defaults"));
    connect(reset, &QPushButton::clicked, this, [this] {
        setSettings(PlannerSettings{});
        onEdited();
    });
    layout->addWidget(reset);
    layout->addStretch(1);

    connectEdits();
    setSettings(PlannerSettings{});
}

QGroupBox* VehicleDock::buildVehicleBox() {
    auto* vehicle = new QGroupBox(tr("Vehicle"));
    auto* vf = new QFormLayout(vehicle);
    model_ = new QComboBox;
    model_->addItem(tr("Bicycle / Ackermann"), static_cast<int>(kinematics::VehicleModel::bicycle));
    model_->addItem(tr("Differential drive"),
                    static_cast<int>(kinematics::VehicleModel::differential));
    model_->addItem(tr("Skid-steer"), static_cast<int>(kinematics::VehicleModel::skid));
    model_->setToolTip(tr("How the vehicle steers (--vehicle bicycle|diff|skid)"));
    vf->addRow(tr("&Model:"), model_);
    wheelbase_ =
        spin(0.5, 10, 0.1, 2, "m", tr("Bicycle model: distance between the axles (--wheelbase)"));
    vf->addRow(tr("&Wheelbase:"), wheelbase_);
    steer_ = spin(5, 60, 1, 1, "°", tr("Bicycle model: maximum steering angle (--max-steer)"));
    vf->addRow(tr("Max &steering:"), steer_);
    min_radius_ =
        spin(0, 50, 0.5, 2, "m",
             tr("Differential/skid: minimum turning radius, 0 = turns on the spot (--min-radius)"));
    vf->addRow(tr("Min &radius:"), min_radius_);
    width_ = spin(0.3, 5, 0.1, 2, "m", tr("Vehicle body width (--width)"));
    vf->addRow(tr("W&idth:"), width_);
    margin_ = spin(0, 2, 0.05, 2, "m", tr("Safety margin on each side (--margin)"));
    vf->addRow(tr("M&argin:"), margin_);
    reverse_ = new QCheckBox(tr("May drive backwards"));
    reverse_->setToolTip(tr("Reeds-Shepp manoeuvres with reversing (--reverse)"));
    vf->addRow(QString(), reverse_);
    radius_label_ = new QLabel;
    radius_label_->setObjectName("minTurningRadius");
    radius_label_->setToolTip(
        tr("Minimum turning radius of this vehicle: wheelbase / tan(max steering) for a bicycle"));
    vf->addRow(tr("Turning radius:"), radius_label_);
    return vehicle;
}

QGroupBox* VehicleDock::buildPlannerBox() {
    auto* planner = new QGroupBox(tr("Planner"));
    auto* pf = new QFormLayout(planner);
    clearance_auto_ = new QCheckBox(tr("Automatic (width/2 + margin)"));
    clearance_auto_->setToolTip(
        tr("Clearance from every obstacle; automatic = half the width plus the margin"));
    clearance_ =
        spin(0, 10, 0.1, 2, "m", tr("Required distance from any blocked cell (--clearance)"));
    pf->addRow(tr("&Clearance:"), clearance_auto_);
    pf->addRow(QString(), clearance_);
    comfort_ = spin(
        0, 20, 0.1, 2, "m",
        tr("Preferred distance from obstacles, kept where it makes the route at most the comfort "
           "detour longer; 0 or not more than the clearance: off (--comfort-clearance)"));
    comfort_->setObjectName("comfortClearance");
    comfort_->setSpecialValueText(tr("Off"));
    pf->addRow(tr("C&omfort clearance:"), comfort_);
    comfort_detour_ =
        spin(0, 50, 1, 0, "%",
             tr("Length the comfort clearance may add to the shortest route, in per cent "
                "(--comfort-detour, as a fraction)"));
    comfort_detour_->setObjectName("comfortDetour");
    pf->addRow(tr("Comfort &detour:"), comfort_detour_);
    trails_ = new QCheckBox(tr("Use the trail network"));
    trails_->setObjectName("useTrails");
    trails_->setToolTip(tr("Off: purely off-road routes (--no-trails)"));
    pf->addRow(QString(), trails_);
    trail_method_ = new QComboBox;
    trail_method_->addItem(tr("Graph"), static_cast<int>(trails::TrailMethod::graph));
    trail_method_->addItem(tr("Wavefront"), static_cast<int>(trails::TrailMethod::wavefront));
    trail_method_->setToolTip(
        tr("Routing along trails: vector graph or the paper's wavefront (--trail-method)"));
    pf->addRow(tr("&Trail method:"), trail_method_);
    search_ = new QComboBox;
    search_->addItem(tr("JPS"), static_cast<int>(planner::SearchMethod::jps));
    search_->addItem(tr("A*"), static_cast<int>(planner::SearchMethod::astar));
    search_->setObjectName("search");
    search_->setToolTip(tr("Grid search for the off-road legs (--search)"));
    pf->addRow(tr("S&earch:"), search_);
    offroad_cost_ =
        spin(1, 5, 0.1, 2, "×",
             tr("Cost of one off-road metre relative to one trail metre (--offroad-cost)"));
    pf->addRow(tr("&Off-road cost:"), offroad_cost_);
    time_limit_ = spin(0.001, 600, 1, 3, "s", tr("Time limit of one plan (--time-limit)"));
    time_limit_->setObjectName("timeLimit");
    time_limit_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    pf->addRow(tr("Time &limit:"), time_limit_);
    cell_auto_ = new QCheckBox(tr("Raster resolution"));
    cell_auto_->setObjectName("cellSizeAuto");
    cell_auto_->setToolTip(
        tr("Grid cell side: automatic is the raster's ground resolution kept within [clearance / "
           "8, clearance / 2], or a value (--cell-size); changing it rebuilds the map"));
    cell_ =
        spin(0.1, 20, 0.1, 2, "m", tr("Grid cell side in metres (--cell-size); rebuilds the map"));
    cell_->setObjectName("cellSize");
    pf->addRow(tr("Cell si&ze:"), cell_auto_);
    pf->addRow(QString(), cell_);
    return planner;
}

QGroupBox* VehicleDock::buildDrivableBox() {
    auto* drive = new QGroupBox(tr("Drivable route"));
    auto* df = new QFormLayout(drive);
    drivable_ = new QCheckBox(tr("Hybrid A* at tight corners"));
    drivable_->setObjectName("drivable");
    drivable_->setToolTip(
        tr("Make the route kinematically feasible: corner detection, Hybrid A*, fillets "
           "(--drivable)"));
    df->addRow(QString(), drivable_);
    smooth_ = new QCheckBox(tr("Smooth the rest"));
    smooth_->setToolTip(tr("Voronoi-field smoother between the Hybrid A* pieces"));
    df->addRow(QString(), smooth_);
    w_obstacle_ =
        spin(0, 10, 0.05, 2, QString(), tr("λo: weight of the obstacle (Voronoi field) term"));
    df->addRow(tr("Obstacle weight λo:"), w_obstacle_);
    w_curvature_ = spin(0, 100, 0.05, 2, QString(), tr("λk: weight of the curvature penalty"));
    df->addRow(tr("Curvature weight λk:"), w_curvature_);
    w_smooth_ = spin(0, 10, 0.05, 2, QString(), tr("λs: weight of the smoothness term"));
    df->addRow(tr("Smoothness weight λs:"), w_smooth_);
    return drive;
}

const std::array<map::CellClass, 10>& VehicleDock::speedClasses() {
    using map::CellClass;
    static const std::array<CellClass, 10> classes{
        CellClass::road,  CellClass::trail, CellClass::free, CellClass::grass,  CellClass::built,
        CellClass::scrub, CellClass::loose, CellClass::rock, CellClass::forest, CellClass::wetland};
    return classes;
}

QDoubleSpinBox* VehicleDock::speedBox(map::CellClass c) const {
    const auto& classes = speedClasses();
    for (std::size_t i = 0; i < classes.size(); ++i)
        if (classes[i] == c) return speed_boxes_[i];
    return nullptr;
}

namespace {
QString speedClassName(map::CellClass c) {
    switch (c) {
        case map::CellClass::road:
            return QObject::tr("Road");
        case map::CellClass::trail:
            return QObject::tr("Trail, track");
        case map::CellClass::free:
            return QObject::tr("Open ground");
        case map::CellClass::grass:
            return QObject::tr("Grass, crop");
        case map::CellClass::built:
            return QObject::tr("Built-up");
        case map::CellClass::scrub:
            return QObject::tr("Scrub");
        case map::CellClass::loose:
            return QObject::tr("Sand, scree");
        case map::CellClass::rock:
            return QObject::tr("Bare rock");
        case map::CellClass::forest:
            return QObject::tr("Forest");
        case map::CellClass::wetland:
            return QObject::tr("Wetland");
        default:
            return QString::fromStdString(std::string(map::to_string(c)));
    }
}
}  // namespace

QGroupBox* VehicleDock::buildProfileBox() {
    auto* box = new QGroupBox(tr("Ground and slope (vehicle profile)"));
    auto* f = new QFormLayout(box);
    preset_ = new QComboBox;
    preset_->setObjectName("profilePreset");
    for (const auto name : terrain::preset_names())
        preset_->addItem(QString::fromUtf8(name.data(), qsizetype(name.size())));
    preset_->setToolTip(
        tr("Built-in profiles: speeds per ground class and slope limit "
           "(--profile); choosing one replaces the fields below"));
    preset_state_ = new QLabel;
    preset_state_->setObjectName("profileModified");
    auto* ph = new QHBoxLayout;
    ph->addWidget(preset_, 1);
    ph->addWidget(preset_state_);
    f->addRow(tr("&Preset:"), ph);
    objective_ = new QComboBox;
    objective_->setObjectName("objective");
    objective_->addItem(tr("Fastest (time)"), static_cast<int>(terrain::Objective::time));
    objective_->addItem(tr("Shortest (length)"), static_cast<int>(terrain::Objective::length));
    objective_->setToolTip(
        tr("What the planner minimises: travel time by the speeds below and "
           "the grade, or length (--objective)"));
    f->addRow(tr("O&bjective:"), objective_);
    max_slope_ = spin(1, 60, 1, 1, "°",
                      tr("Ground steeper than this is blocked (--max-slope); changing it rebuilds "
                         "the map and plans again"));
    max_slope_->setObjectName("maxSlope");
    f->addRow(tr("Slope &limit:"), max_slope_);
    speeds_ = new QTableWidget(int(speedClasses().size()), 2);
    speeds_->setObjectName("speedTable");
    speeds_->setHorizontalHeaderLabels({tr("Ground"), tr("Speed")});
    speeds_->verticalHeader()->setVisible(false);
    speeds_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    speeds_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    speeds_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    speeds_->setSelectionMode(QAbstractItemView::NoSelection);
    speeds_->setToolTip(tr("Speed on level ground per class, km/h; 0 = impassable"));
    for (std::size_t i = 0; i < speedClasses().size(); ++i) {
        const map::CellClass c = speedClasses()[i];
        const map::Rgba rgba = map::cell_colour(c);
        QPixmap pm(12, 12);
        pm.fill(QColor(rgba.r, rgba.g, rgba.b));
        speeds_->setItem(int(i), 0, new QTableWidgetItem(QIcon(pm), speedClassName(c)));
        auto* sb = spin(0, 150, 1, 1, "km/h",
                        tr("Speed on %1, km/h (0 = impassable)").arg(speedClassName(c)));
        sb->setSpecialValueText(tr("impassable"));
        sb->setObjectName(
            QStringLiteral("speed_%1").arg(QString::fromStdString(std::string(map::to_string(c)))));
        speeds_->setCellWidget(int(i), 1, sb);
        speed_boxes_[i] = sb;
    }
    speeds_->resizeRowsToContents();
    speeds_->setMinimumHeight(speeds_->horizontalHeader()->height() +
                              speeds_->rowHeight(0) * int(speedClasses().size()) + 4);
    f->addRow(speeds_);
    connect(preset_, &QComboBox::activated, this, [this](int) {
        try {
            const terrain::VehicleProfile p = terrain::preset(preset_->currentText().toStdString());
            showProfile(p);
            onEdited();
        } catch (const std::exception&) {
        }
    });
    return box;
}

void VehicleDock::showProfile(const terrain::VehicleProfile& p) {
    const bool was = updating_;
    updating_ = true;
    profile_ = p;
    const QString name = QString::fromStdString(p.name);
    if (preset_->findText(name) < 0) preset_->addItem(name);
    preset_->setCurrentIndex(preset_->findText(name));
    max_slope_->setValue(p.max_slope_deg);
    for (std::size_t i = 0; i < speedClasses().size(); ++i)
        speed_boxes_[i]->setValue(p.speed_kmh_of(speedClasses()[i]));
    updating_ = was;
}

void VehicleDock::connectEdits() {
    connect(max_slope_, &QDoubleSpinBox::valueChanged, this, [this] { onEdited(); });
    for (auto* s : speed_boxes_)
        connect(s, &QDoubleSpinBox::valueChanged, this, [this] { onEdited(); });
    connect(objective_, &QComboBox::currentIndexChanged, this, [this] { onEdited(); });
    for (auto* s :
         {wheelbase_, steer_, min_radius_, width_, margin_, clearance_, comfort_, comfort_detour_,
          offroad_cost_, time_limit_, cell_, w_obstacle_, w_curvature_, w_smooth_})
        connect(s, &QDoubleSpinBox::valueChanged, this, [this] { onEdited(); });
    for (auto* c : {reverse_, clearance_auto_, trails_, cell_auto_, drivable_, smooth_})
        connect(c, &QCheckBox::toggled, this, [this] { onEdited(); });
    for (auto* c : {model_, trail_method_, search_})
        connect(c, &QComboBox::currentIndexChanged, this, [this] { onEdited(); });
}

void VehicleDock::setSettings(const PlannerSettings& s) {
    updating_ = true;
    model_->setCurrentIndex(model_->findData(static_cast<int>(s.model)));
    wheelbase_->setValue(s.wheelbase_m);
    steer_->setValue(s.max_steer_deg);
    min_radius_->setValue(s.min_radius_m);
    width_->setValue(s.width_m);
    margin_->setValue(s.margin_m);
    reverse_->setChecked(s.reverse);
    clearance_auto_->setChecked(!s.clearance_override_m);
    clearance_->setValue(s.clearance_m());
    comfort_->setValue(s.comfort_clearance_m);
    comfort_detour_->setValue(s.comfort_detour_pct);
    trails_->setChecked(s.use_trails);
    trail_method_->setCurrentIndex(trail_method_->findData(static_cast<int>(s.trail_method)));
    search_->setCurrentIndex(search_->findData(static_cast<int>(s.search)));
    offroad_cost_->setValue(s.offroad_cost_factor);
    time_limit_->setValue(s.time_limit_s);
    cell_auto_->setChecked(!s.cell_size_m);
    cell_->setValue(s.cell_size_m.value_or(0.5));
    drivable_->setChecked(s.drivable);
    smooth_->setChecked(s.smooth);
    w_obstacle_->setValue(s.w_obstacle);
    w_curvature_->setValue(s.w_curvature);
    w_smooth_->setValue(s.w_smooth);
    objective_->setCurrentIndex(objective_->findData(static_cast<int>(s.objective)));
    showProfile(s.profile);
    updating_ = false;
    updateDerived();
}

PlannerSettings VehicleDock::settings() const {
    PlannerSettings s;
    s.model = static_cast<kinematics::VehicleModel>(model_->currentData().toInt());
    s.wheelbase_m = wheelbase_->value();
    s.max_steer_deg = steer_->value();
    s.min_radius_m = min_radius_->value();
    s.width_m = width_->value();
    s.margin_m = margin_->value();
    s.reverse = reverse_->isChecked();
    if (!clearance_auto_->isChecked()) s.clearance_override_m = clearance_->value();
    s.comfort_clearance_m = comfort_->value();
    s.comfort_detour_pct = comfort_detour_->value();
    s.use_trails = trails_->isChecked();
    s.trail_method = static_cast<trails::TrailMethod>(trail_method_->currentData().toInt());
    s.search = static_cast<planner::SearchMethod>(search_->currentData().toInt());
    s.offroad_cost_factor = offroad_cost_->value();
    s.time_limit_s = time_limit_->value();
    if (!cell_auto_->isChecked()) s.cell_size_m = cell_->value();
    s.drivable = drivable_->isChecked();
    s.smooth = smooth_->isChecked();
    s.w_obstacle = w_obstacle_->value();
    s.w_curvature = w_curvature_->value();
    s.w_smooth = w_smooth_->value();
    s.objective = static_cast<terrain::Objective>(objective_->currentData().toInt());
    s.profile = profile_;
    s.profile.name = preset_->currentText().toStdString();
    s.profile.max_slope_deg = max_slope_->value();
    for (std::size_t i = 0; i < speedClasses().size(); ++i)
        s.profile.speed_kmh[static_cast<std::size_t>(speedClasses()[i])] = speed_boxes_[i]->value();
    return s;
}

void VehicleDock::updateDerived() {
    const PlannerSettings s = settings();
    const bool bicycle = s.model == kinematics::VehicleModel::bicycle;
    wheelbase_->setEnabled(bicycle);
    steer_->setEnabled(bicycle);
    min_radius_->setEnabled(!bicycle);
    clearance_->setEnabled(!clearance_auto_->isChecked());
    if (clearance_auto_->isChecked()) {
        const QSignalBlocker block(clearance_);
        clearance_->setValue(s.clearance_m());
    }
    trail_method_->setEnabled(s.use_trails);
    cell_->setEnabled(!cell_auto_->isChecked());
    smooth_->setEnabled(s.drivable);
    for (auto* w : {w_obstacle_, w_curvature_, w_smooth_}) w->setEnabled(s.drivable && s.smooth);
    offroad_cost_->setEnabled(s.objective == terrain::Objective::length);
    bool is_preset = false;
    try {
        is_preset = terrain::preset(s.profile.name) == s.profile;
    } catch (const std::exception&) {
    }
    preset_state_->setText(is_preset ? QString() : tr("(modified)"));
    const double rho = s.min_turning_radius_m();
    radius_label_->setText(
        rho > 0 ? tr("%1 m (max curvature %2 1/m)").arg(rho, 0, 'f', 2).arg(1.0 / rho, 0, 'f', 3)
                : tr("0 m (turns on the spot)"));
}

void VehicleDock::onEdited() {
    if (updating_) return;
    updateDerived();
    emit settingsEdited(settings());
}

}  // namespace offroad::gui
