#include "gui/route_dock.hpp"

#include <algorithm>
#include <cmath>

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include "gui/commands.hpp"
#include "gui/scene_geo.hpp"
#include "gui/scene_overlay.hpp"
#include "offroad/planner/stages.hpp"

namespace offroad::gui {

namespace {

/// The seconds a query spent building the planner's structures (the one-off keys of its times,
/// of both rules' caches): zero when the preparation had built them before.
double preparation_s(const common::StageTimes& times) {
    double sum = 0.0;
    for (int k = 0; k < planner::kTimeKeyCount; ++k) {
        const auto key = static_cast<planner::TimeKey>(k);
        if (!planner::is_one_off(key)) continue;
        sum += times.get(planner::time_key(key, false)) + times.get(planner::time_key(key, true));
    }
    return sum;
}

// The progress bar counts the stages of one try (planner::PlanStage prepare .. drivable); a
// second try's ground_replan and its stages show as the last.
constexpr int kStageCount = planner::kTryStageCount;

QString kindLabel(route::SegmentKind k) {
    switch (k) {
        case route::SegmentKind::trail:
            return QObject::tr("Trail");
        case route::SegmentKind::offroad:
            return QObject::tr("Off-road grid");
        case route::SegmentKind::hybrid_astar:
            return QObject::tr("Hybrid A*");
        case route::SegmentKind::smoothed:
            return QObject::tr("Smoothed");
    }
    return {};
}

QIcon swatch(const QColor& c) {
    QPixmap pm(24, 8);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.fillRect(QRect(0, 1, 24, 6), c);
    return QIcon(pm);
}

QIcon cellSwatch(map::CellClass c) {
    const map::Rgba rgba = map::cell_colour(c);
    return swatch(QColor(rgba.r, rgba.g, rgba.b));
}

}  // namespace

QString formatDuration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return QStringLiteral("—");
    const long long total = std::llround(seconds);
    const long long h = total / 3600;
    const long long m = (total % 3600) / 60;
    const long long sec = total % 60;
    if (h > 0)
        return QObject::tr("%1 h %2 min %3 s")
            .arg(h)
            .arg(m, 2, 10, QChar('0'))
            .arg(sec, 2, 10, QChar('0'));
    if (m > 0) return QObject::tr("%1 min %2 s").arg(m).arg(sec, 2, 10, QChar('0'));
    return QObject::tr("%1 s").arg(sec);
}

RouteDock::RouteDock(Session& session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    auto* buttons = new QHBoxLayout;
    plan_ = new QPushButton(tr("&Plan (F5)"));
    plan_->setObjectName("planButton");
    plan_->setToolTip(tr("Plan a route from the start to the goal on a worker thread"));
    cancel_ = new QPushButton(tr("&Cancel"));
    cancel_->setObjectName("cancelButton");
    cancel_->setToolTip(tr("Stop the running plan (Shift+F5)"));
    cancel_->setEnabled(false);
    buttons->addWidget(plan_);
    buttons->addWidget(cancel_);
    layout->addLayout(buttons);
    connect(plan_, &QPushButton::clicked, this, &RouteDock::planRequested);
    connect(cancel_, &QPushButton::clicked, this, &RouteDock::cancelRequested);

    progress_ = new QProgressBar;
    progress_->setRange(0, kStageCount);
    progress_->setValue(0);
    progress_->setFormat(tr("idle"));
    layout->addWidget(progress_);

    status_ = new QLabel(tr("No route yet"));
    status_->setObjectName("routeStatus");
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(status_);

    figures_ = new QTableWidget(0, 2);
    figures_->setObjectName("routeFigures");
    figures_->horizontalHeader()->setVisible(false);
    figures_->verticalHeader()->setVisible(false);
    figures_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    figures_->horizontalHeader()->setStretchLastSection(true);
    figures_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    figures_->setSelectionMode(QAbstractItemView::NoSelection);
    figures_->setMinimumHeight(200);
    layout->addWidget(figures_, 1);

    auto* poses = new QGroupBox(tr("Start and goal (lon, lat °, bearing ° from north)"));
    auto* pl = new QFormLayout(poses);
    pl->addRow(tr("Start:"), makePoseEditor(PoseRole::start));
    pl->addRow(tr("Goal:"), makePoseEditor(PoseRole::goal));
    layout->addWidget(poses);

    connect(&session_, &Session::posesChanged, this, &RouteDock::refreshPoses);
    connect(&session_, &Session::mapLoaded, this, &RouteDock::refreshPoses);
    connect(&session_, &Session::planFinished, this, &RouteDock::refreshResult);
    connect(&session_, &Session::planError, this, &RouteDock::showError);
    connect(&session_, &Session::planProgress, this, &RouteDock::onProgress);
    connect(&session_, &Session::planStarted, this, [this] {
        plan_->setEnabled(false);
        cancel_->setEnabled(true);
        progress_->setValue(0);
        progress_->setFormat(tr("starting…"));
        status_->setText(tr("Planning…"));
    });
    connect(&session_, &Session::idleChanged, this, [this](bool) {
        plan_->setEnabled(!session_.planning());
        cancel_->setEnabled(session_.planning());
        if (!session_.planning()) {
            progress_->setValue(progress_->maximum());
            progress_->setFormat(tr("idle"));
        }
    });
    auto stale = [this] {
        if (session_.resultStale() && session_.lastOutcome() && !session_.planning())
            status_->setText(tr("Route out of date: the areas or poses changed (F5 to re-plan)"));
    };
    connect(&session_, &Session::areasChanged, this, stale);
    connect(&session_, &Session::posesChanged, this, stale);
    refreshResult();
    refreshPoses();
}

QString RouteDock::figure(const QString& name) const {
    for (int r = 0; r < figures_->rowCount(); ++r)
        if (figures_->item(r, 0) && figures_->item(r, 0)->text() == name)
            return figures_->item(r, 1) ? figures_->item(r, 1)->text() : QString();
    return {};
}

QString RouteDock::figureToolTip(const QString& name) const {
    for (int r = 0; r < figures_->rowCount(); ++r)
        if (figures_->item(r, 0) && figures_->item(r, 0)->text() == name)
            return figures_->item(r, 1) ? figures_->item(r, 1)->toolTip() : QString();
    return {};
}

QString RouteDock::statusText() const {
    return status_->text();
}

void RouteDock::showError(const QString& message) {
    status_->setText(
        QStringLiteral("<span style='color:#c00000'>%1</span>").arg(message.toHtmlEscaped()));
}

void RouteDock::showStatus(const QString& message) {
    status_->setText(message);
}

void RouteDock::onProgress(const QString& stage) {
    const auto known = planner::parse_plan_stage(stage.toStdString());
    const int i =
        known && static_cast<int>(*known) < kStageCount ? static_cast<int>(*known) : kStageCount;
    progress_->setValue(std::min(i, kStageCount - 1));
    progress_->setFormat(
        tr("%1 (%2 of %3)").arg(stage).arg(std::min(i + 1, kStageCount)).arg(kStageCount));
}

QWidget* RouteDock::makePoseEditor(PoseRole role) {
    auto* w = new QWidget;
    auto* h = new QHBoxLayout(w);
    h->setContentsMargins(0, 0, 0, 0);
    PoseEditor& e = editors_[static_cast<int>(role)];
    const QString who = role == PoseRole::start ? "start" : "goal";
    auto make = [&](double lo, double hi, int decimals, const QString& tip, const QString& name) {
        auto* s = new QDoubleSpinBox;
        s->setRange(lo, hi);
        s->setDecimals(decimals);
        s->setKeyboardTracking(false);
        s->setToolTip(tip);
        s->setObjectName(who + name);
        s->setButtonSymbols(QAbstractSpinBox::NoButtons);
        h->addWidget(s);
        connect(s, &QDoubleSpinBox::valueChanged, this, [this, role] {
            editors_[static_cast<int>(role)].edited = true;
            commitPose(role);
        });
        return s;
    };
    e.lon = make(-180, 180, 7, tr("Longitude, degrees east (WGS 84)"), "Lon");
    e.lat = make(-90, 90, 7, tr("Latitude, degrees north (WGS 84)"), "Lat");
    e.bearing =
        make(-1, 360, 1, tr("Compass bearing, degrees clockwise from north; '—' = any heading"),
             "Bearing");
    e.bearing->setSpecialValueText(QStringLiteral("—"));
    e.bearing->setSuffix(QStringLiteral("°"));
    e.state = new QLabel;
    e.state->setObjectName(who + "State");
    e.state->setToolTip(
        tr("Not placed yet: use the %1 tool (%2) or type a position and press Enter")
            .arg(role == PoseRole::start ? tr("Start") : tr("Goal"))
            .arg(role == PoseRole::start ? "S" : "G"));
    h->addWidget(e.state);
    return w;
}

void RouteDock::commitPose(PoseRole role) {
    PoseEditor& e = editors_[static_cast<int>(role)];
    if (!e.edited) return;
    e.edited = false;
    const auto* frame = session_.frame();
    if (!frame) return;
    const auto p = frame->wgs84_to_planning(e.lon->value(), e.lat->value());
    if (!p) {
        showError(tr("That position cannot be projected to the map's planning frame"));
        return;
    }
    std::optional<double> bearing;
    if (e.bearing->value() >= 0) bearing = normaliseBearing(e.bearing->value());
    const auto& old = session_.pose(role);
    if (old && std::hypot(old->position_m.x - p->x, old->position_m.y - p->y) < 1e-3 &&
        old->bearing_deg.has_value() == bearing.has_value() &&
        (!bearing || std::abs(*old->bearing_deg - *bearing) < 1e-6))
        return;
    session_.undoStack()->push(new SetPoseCommand(session_, role, planner::Pose{*p, bearing}));
}

void RouteDock::refreshPoses() {
    const auto* frame = session_.frame();
    for (const PoseRole role : {PoseRole::start, PoseRole::goal}) {
        PoseEditor& e = editors_[static_cast<int>(role)];
        const QSignalBlocker b1(e.lon), b2(e.lat), b3(e.bearing);
        const auto& pose = session_.pose(role);
        std::optional<geo::XY> ll;
        if (frame && pose)
            ll = frame->planning_to_wgs84(pose->position_m.x, pose->position_m.y);
        else if (frame) {  // suggest the map centre until a pose is placed
            const auto& g = frame->grid();
            const auto c = g.grid_to_planning(g.width / 2.0, g.height / 2.0);
            ll = frame->planning_to_wgs84(c.x, c.y);
        }
        if (ll) {
            e.lon->setValue(ll->x);
            e.lat->setValue(ll->y);
        }
        e.bearing->setValue(pose && pose->bearing_deg ? *pose->bearing_deg : -1.0);
        // Until placed, the fields only suggest the map centre: say so.
        e.state->setText(pose ? QString() : tr("<i>not placed</i>"));
        for (auto* f : {e.lon, e.lat, e.bearing}) {
            QPalette pal = f->palette();
            pal.setColor(QPalette::Text, pose ? palette().color(QPalette::Text)
                                              : palette().color(QPalette::PlaceholderText));
            f->setPalette(pal);
        }
        e.edited = false;
    }
}

int RouteDock::addFigure(const QString& name, const QString& value, const QIcon& icon) {
    const int r = figures_->rowCount();
    figures_->insertRow(r);
    figures_->setItem(r, 0, new QTableWidgetItem(icon, name));
    figures_->setItem(r, 1, new QTableWidgetItem(value));
    return r;
}

void RouteDock::addCrossingsRow(const std::vector<map::RouteCrossing>& crossings) {
    // "2 bridges, 1 level crossing, 1 gate" in the order first met; each one in the tooltip.
    std::vector<std::pair<std::string, int>> counts;
    QStringList where;
    for (const auto& c : crossings) {
        auto it = std::find_if(counts.begin(), counts.end(),
                               [&](const auto& k) { return k.first == c.kind; });
        if (it == counts.end()) {
            counts.emplace_back(c.kind, 1);
        } else {
            ++it->second;
        }
        where << tr("%1 at %2 m").arg(crossingName(c.kind)).arg(c.along_m, 0, 'f', 0);
    }
    QStringList parts;
    for (const auto& [kind, n] : counts) parts << tr("%1 × %2").arg(n).arg(crossingName(kind));
    const int r =
        addFigure(tr("Crossings"), parts.isEmpty() ? tr("none") : parts.join(QStringLiteral(", ")));
    if (!where.isEmpty()) figures_->item(r, 1)->setToolTip(where.join(QLatin1Char('\n')));
}

QString RouteDock::crossingName(const std::string& kind) {
    if (kind == "bridge") return tr("bridge");
    if (kind == "tunnel") return tr("tunnel");
    if (kind == "level_crossing") return tr("level crossing");
    if (kind == "ford") return tr("ford");
    // A barrier node left open: its OSM kind ("gate", "lift_gate", ...), readable.
    return QString::fromStdString(kind).replace(QLatin1Char('_'), QLatin1Char(' '));
}

void RouteDock::addReportRows(const terrain::RouteReport& rep,
                              const terrain::VehicleProfile& profile) {
    auto row = [this](const QString& name, const QString& value, const QIcon& icon = {}) {
        return addFigure(name, value, icon);
    };
    eta_row_ = row(
        tr("ETA"),
        tr("%1 (%2 profile)").arg(formatDuration(rep.eta_s), QString::fromStdString(profile.name)));
    if (rep.has_elevation) {
        row(tr("Climb"), tr("%1 m").arg(rep.climb_m, 0, 'f', 0));
        row(tr("Descent"), tr("%1 m").arg(rep.descent_m, 0, 'f', 0));
        row(tr("Max grade"), tr("%1 %").arg(rep.max_grade_pct, 0, 'f', 1));
        const int r = row(tr("Max terrain slope"), tr("%1° (limit %2°)")
                                                       .arg(rep.max_slope_deg, 0, 'f', 1)
                                                       .arg(profile.max_slope_deg, 0, 'f', 1));
        if (rep.max_slope_deg > profile.max_slope_deg)
            figures_->item(r, 1)->setForeground(QColor(200, 0, 0));
    } else {
        row(tr("Climb"), tr("— (no DEM)"));
    }
    for (const auto& [name, m] : rep.length_by_ground_m) {
        const auto c = map::cell_class_from_string(name);
        row(tr("On %1").arg(
                QString::fromStdString(name == "free" ? std::string("open ground") : name)),
            tr("%1 m").arg(m, 0, 'f', 1), c ? cellSwatch(*c) : QIcon());
    }
}

void RouteDock::refreshResult() {
    eta_row_ = -1;
    figures_->setRowCount(0);
    auto row = [this](const QString& name, const QString& value, const QIcon& icon = {}) {
        return addFigure(name, value, icon);
    };
    const auto& o = session_.lastOutcome();
    // The legend is always there, with each kind's length when there is a route.
    std::vector<std::pair<route::SegmentKind, double>> by_kind;
    if (o && o->result.ok()) by_kind = o->result.route.length_by_kind_m();
    if (o && o->result.ok()) {
        const auto& r = o->result;
        row(tr("Length"), tr("%1 m").arg(r.route.length_m(), 0, 'f', 1));
    }
    for (int k = 0; k < route::kSegmentKindCount; ++k) {
        const auto kind = static_cast<route::SegmentKind>(k);
        double len = 0.0;
        for (const auto& [kk, m] : by_kind)
            if (kk == kind) len = m;
        row(kindLabel(kind),
            o && o->result.ok() ? tr("%1 m").arg(len, 0, 'f', 1) : QStringLiteral("—"),
            swatch(SceneOverlay::segmentColour(kind)));
    }
    if (!o) return;
    const auto& r = o->result;
    if (!r.ok()) {
        showError(QString::fromStdString(r.error));
        if (r.narrowest_passage) {
            const auto& np = *r.narrowest_passage;
            QString where;
            if (const auto* frame = session_.frame())
                if (const auto ll = frame->planning_to_wgs84(np.position_m.x, np.position_m.y))
                    where = tr(" at %1, %2").arg(ll->x, 0, 'f', 6).arg(ll->y, 0, 'f', 6);
            row(tr("Narrowest passage"), tr("%1%2: %3 m wide (the vehicle needs %4 m)")
                                             .arg(QString::fromStdString(np.kind), where)
                                             .arg(np.width_m, 0, 'f', 2)
                                             .arg(np.need_m, 0, 'f', 2));
        }
        for (const auto& [stage, s] : r.times.stages())
            row(tr("Time %1").arg(QString::fromStdString(stage)), tr("%1 s").arg(s, 0, 'f', 3));
        return;
    }
    addReportRows(r.report, o->settings.profile);
    addCrossingsRow(o->crossings);
    const double kappa_max = o->settings.vehicle().max_curvature();
    // The metric is measured on the resampled route: allow 1 % for its discretisation.
    const bool over = std::isfinite(kappa_max) && r.metrics.max_abs_curvature > kappa_max * 1.01;
    row(tr("Max curvature"),
        std::isfinite(kappa_max)
            ? tr("%1 1/m (vehicle limit %2 1/m%3)")
                  .arg(r.metrics.max_abs_curvature, 0, 'f', 3)
                  .arg(kappa_max, 0, 'f', 3)
                  .arg(over ? tr(", EXCEEDED") : QString())
            : tr("%1 1/m (vehicle turns on the spot)").arg(r.metrics.max_abs_curvature, 0, 'f', 3));
    if (over) figures_->item(figures_->rowCount() - 1, 1)->setForeground(QColor(200, 0, 0));
    row(tr("Min clearance"), tr("%1 m (required %2 m)")
                                 .arg(r.metrics.mod_m, 0, 'f', 2)
                                 .arg(o->settings.clearance_m(), 0, 'f', 2));
    row(tr("CSD"), tr("%1 1/m").arg(r.metrics.csd, 0, 'f', 4));
    if (o->settings.reverse) row(tr("Stops to reverse"), QString::number(r.metrics.cusps));
    if (o->settings.drivable)
        row(tr("Hybrid A* pieces"), tr("%1 of %2 solved, %3 fillets")
                                        .arg(r.drivable.hybrid_pieces)
                                        .arg(r.drivable.pieces)
                                        .arg(r.drivable.fillets));
    for (const auto& [stage, s] : r.times.stages())
        row(tr("Time %1").arg(QString::fromStdString(stage)), tr("%1 s").arg(s, 0, 'f', 3));
    const double prep = preparation_s(r.times);
    row(tr("Query time"), tr("%1 s").arg(r.times.get("total"), 0, 'f', 3));
    row(tr("Preparation"), prep > 0.0 ? tr("%1 s (built for this query)").arg(prep, 0, 'f', 3)
                                      : tr("none (ready before the query)"));
    row(tr("Wall time"), tr("%1 s").arg(o->wall_s, 0, 'f', 3));
    status_->setText(tr("Route %1 m, %2 segments, ETA %3%4")
                         .arg(r.route.length_m(), 0, 'f', 1)
                         .arg(r.route.segments.size())
                         .arg(formatDuration(r.report.eta_s))
                         .arg(r.report.has_elevation
                                  ? tr(", climb %1 m").arg(r.report.climb_m, 0, 'f', 0)
                                  : QString()));
}

}  // namespace offroad::gui
