#include "gui/profile_plot.hpp"

#include <algorithm>
#include <cmath>

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QLabel>
#include <QLineSeries>
#include <QMouseEvent>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>

namespace offroad::gui {

namespace {

constexpr double kGentlePct = 8.0;
constexpr double kSteepPct = 15.0;
/// At most this many coloured runs (a long route's grades are pooled in windows, steepest wins).
constexpr int kMaxRuns = 150;

int gradeClass(double grade_pct) {
    const double g = std::abs(grade_pct);
    return g < kGentlePct ? 0 : g < kSteepPct ? 1 : 2;
}

}  // namespace

QColor ProfilePlot::gradeColour(double grade_pct) {
    switch (gradeClass(grade_pct)) {
        case 0:
            return QColor(40, 170, 60);
        case 1:
            return QColor(230, 190, 0);
        default:
            return QColor(215, 40, 30);
    }
}

ProfilePlot::ProfilePlot(QWidget* parent) : QWidget(parent) {
    qRegisterMetaType<std::optional<geo::XY>>();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    readout_ = new QLabel(tr("No route yet"));
    readout_->setObjectName("profileReadout");
    readout_->setToolTip(
        tr("Move the mouse over the profile: the elevation and grade there, and "
           "a marker at that point of the route on the map. Line colour: grade "
           "below 8 % green, below 15 % yellow, steeper red."));
    layout->addWidget(readout_);
    chart_ = new QChart;
    chart_->legend()->hide();
    chart_->setMargins(QMargins(4, 4, 4, 4));
    chart_->setBackgroundRoundness(0);
    line_ = new QLineSeries;
    line_->setPen(QPen(QColor(60, 60, 60), 1.0));
    cursor_ = new QLineSeries;
    cursor_->setPen(QPen(QColor(30, 30, 120), 1.0, Qt::DashLine));
    marker_ = new QScatterSeries;
    marker_->setMarkerSize(10.0);
    marker_->setColor(QColor(255, 255, 255));
    marker_->setBorderColor(QColor(30, 30, 120));
    x_axis_ = new QValueAxis;
    x_axis_->setTitleText(tr("Distance (m)"));
    x_axis_->setLabelFormat("%.0f");
    y_axis_ = new QValueAxis;
    y_axis_->setTitleText(tr("Elevation (m)"));
    y_axis_->setLabelFormat("%.0f");
    chart_->addAxis(x_axis_, Qt::AlignBottom);
    chart_->addAxis(y_axis_, Qt::AlignLeft);
    for (QAbstractSeries* s :
         {static_cast<QAbstractSeries*>(line_), static_cast<QAbstractSeries*>(cursor_),
          static_cast<QAbstractSeries*>(marker_)}) {
        chart_->addSeries(s);
        s->attachAxis(x_axis_);
        s->attachAxis(y_axis_);
    }
    view_ = new QChartView(chart_);
    view_->setObjectName("profileChart");
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setMinimumHeight(140);
    view_->setMouseTracking(true);
    view_->viewport()->setMouseTracking(true);
    view_->viewport()->installEventFilter(this);
    layout->addWidget(view_, 1);
    clear();
}

void ProfilePlot::clear() {
    samples_.clear();
    for (QLineSeries* s : runs_) {
        chart_->removeSeries(s);
        delete s;
    }
    runs_.clear();
    run_count_ = 0;
    line_->clear();
    clearHover();
    x_axis_->setRange(0.0, 100.0);
    y_axis_->setRange(0.0, 100.0);
    readout_->setText(tr("No route yet"));
}

void ProfilePlot::setReport(const terrain::RouteReport& report) {
    clear();
    QList<QPointF> points;
    for (const auto& s : report.samples) {
        if (!s.elevation_m) continue;
        samples_.push_back({s.distance_m, *s.elevation_m, s.grade_pct, s.position_m});
        points.append(QPointF(s.distance_m, *s.elevation_m));
    }
    if (samples_.empty()) {
        readout_->setText(report.samples.empty()
                              ? tr("No route yet")
                              : tr("No elevation along the route: add a DEM (File ▸ Add "
                                   "Elevation)"));
        return;
    }
    line_->replace(points);
    const auto [lo, hi] = std::minmax_element(
        samples_.begin(), samples_.end(),
        [](const Sample& a, const Sample& b) { return a.elevation_m < b.elevation_m; });
    const double pad = std::max(2.0, 0.08 * (hi->elevation_m - lo->elevation_m));
    y_min_ = lo->elevation_m - pad;
    y_max_ = hi->elevation_m + pad;
    x_axis_->setRange(0.0, std::max(1.0, samples_.back().distance_m));
    y_axis_->setRange(y_min_, y_max_);
    addRuns();
    readout_->setText(tr("%1 m of route, climb %2 m, descent %3 m: hover for elevation and grade")
                          .arg(samples_.back().distance_m, 0, 'f', 0)
                          .arg(report.climb_m, 0, 'f', 0)
                          .arg(report.descent_m, 0, 'f', 0));
}

void ProfilePlot::addRuns() {
    const int n = static_cast<int>(samples_.size());
    const int window = std::max(1, (n + kMaxRuns - 1) / kMaxRuns);
    // Grade class per window (its steepest sample), then runs of equal classes.
    int run_start = 0;
    int run_class = -1;
    auto flush = [&](int end) {  // samples [run_start, end] (end: the next run's first)
        if (run_class < 0 || end <= run_start) return;
        auto* s = new QLineSeries;
        for (int i = run_start; i <= end; ++i)
            s->append(samples_[std::size_t(i)].distance_m, samples_[std::size_t(i)].elevation_m);
        s->setPen(QPen(gradeColour(run_class == 0   ? 0.0
                                   : run_class == 1 ? kGentlePct
                                                    : kSteepPct),
                       3.0));
        chart_->addSeries(s);
        s->attachAxis(x_axis_);
        s->attachAxis(y_axis_);
        runs_.push_back(s);
    };
    for (int w0 = 0; w0 < n; w0 += window) {
        int cls = 0;
        for (int i = w0; i < std::min(n, w0 + window); ++i)
            cls = std::max(cls, gradeClass(samples_[std::size_t(i)].grade_pct));
        if (cls != run_class) {
            flush(w0);
            run_start = w0;
            run_class = cls;
        }
    }
    flush(n - 1);
    run_count_ = static_cast<int>(runs_.size());
    // The cursor and the marker stay on top of the runs.
    for (QAbstractSeries* s :
         {static_cast<QAbstractSeries*>(cursor_), static_cast<QAbstractSeries*>(marker_)}) {
        chart_->removeSeries(s);
        chart_->addSeries(s);
        s->attachAxis(x_axis_);
        s->attachAxis(y_axis_);
    }
}

int ProfilePlot::pointCount() const {
    return static_cast<int>(line_->count());
}

void ProfilePlot::hoverDistance(double distance_m) {
    if (samples_.empty()) return;
    const auto it = std::lower_bound(samples_.begin(), samples_.end(), distance_m,
                                     [](const Sample& s, double d) { return s.distance_m < d; });
    auto i = static_cast<int>(it - samples_.begin());
    if (i >= static_cast<int>(samples_.size())) i = static_cast<int>(samples_.size()) - 1;
    if (i > 0 && std::abs(samples_[std::size_t(i - 1)].distance_m - distance_m) <
                     std::abs(samples_[std::size_t(i)].distance_m - distance_m))
        --i;
    const Sample& s = samples_[std::size_t(i)];
    hovered_ = i;
    marker_->replace(QList<QPointF>{QPointF(s.distance_m, s.elevation_m)});
    cursor_->replace(QList<QPointF>{QPointF(s.distance_m, y_min_), QPointF(s.distance_m, y_max_)});
    readout_->setText(tr("%1 m: elevation %2 m, grade %3 %")
                          .arg(s.distance_m, 0, 'f', 0)
                          .arg(s.elevation_m, 0, 'f', 1)
                          .arg(s.grade_pct, 0, 'f', 1));
    emit hovered(s.position_m);
}

void ProfilePlot::clearHover() {
    const bool had = hovered_.has_value();
    hovered_.reset();
    marker_->clear();
    cursor_->clear();
    if (had) emit hovered(std::nullopt);
}

QString ProfilePlot::readout() const {
    return readout_->text();
}

bool ProfilePlot::eventFilter(QObject* watched, QEvent* event) {
    if (watched == view_->viewport()) {
        if (event->type() == QEvent::MouseMove && !samples_.empty()) {
            const auto* me = static_cast<QMouseEvent*>(event);
            const QPointF scene = view_->mapToScene(me->position().toPoint());
            const QPointF value = chart_->mapToValue(chart_->mapFromScene(scene), line_);
            if (chart_->plotArea().contains(chart_->mapFromScene(scene)))
                hoverDistance(value.x());
            else
                clearHover();
        } else if (event->type() == QEvent::Leave) {
            clearHover();
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace offroad::gui
