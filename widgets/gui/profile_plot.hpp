#pragma once
// ProfilePlot: the route's elevation profile (Qt Charts) — distance vs elevation of the route
// report's samples, the line coloured by |grade| (green, yellow, red), and a hover marker: moving
// the mouse over the chart shows the elevation and grade at that distance and reports the route
// position there (the map draws a marker at it).

#include <optional>
#include <vector>

#include <QColor>
#include <QString>
#include <QWidget>

#include "offroad/geo/frame.hpp"
#include "offroad/terrain/route_report.hpp"

class QLabel;
class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace offroad::gui {

class ProfilePlot : public QWidget {
    Q_OBJECT
  public:
    explicit ProfilePlot(QWidget* parent = nullptr);

    /// Shows the samples of the report that have an elevation; without any, an empty chart and
    /// why ("no DEM").
    void setReport(const terrain::RouteReport& report);
    void clear();
    /// Points of the elevation line (one per sample with an elevation).
    int pointCount() const;
    /// Coloured runs drawn over it (grade classes).
    int runCount() const { return run_count_; }
    QChartView* chartView() const { return view_; }
    /// The chart's line of all the points (tests map distances to screen positions with it).
    QLineSeries* elevationSeries() const { return line_; }

    /// What moving the mouse to this route distance does: the nearest sample is marked on the
    /// chart, the readout shows it, and hovered() reports its position.
    void hoverDistance(double distance_m);
    void clearHover();
    std::optional<int> hoveredSample() const { return hovered_; }
    QString readout() const;

    /// The colour of a grade: green below 8 %, yellow below 15 %, red from 15 % (|grade|).
    static QColor gradeColour(double grade_pct);

  signals:
    /// The route position (planning metres) under the hover; nullopt when the mouse left.
    void hovered(std::optional<offroad::geo::XY> position_m);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    struct Sample {
        double distance_m;
        double elevation_m;
        double grade_pct;
        geo::XY position_m;
    };
    void addRuns();

    QChart* chart_ = nullptr;
    QChartView* view_ = nullptr;
    QLineSeries* line_ = nullptr;
    QLineSeries* cursor_ = nullptr;
    QScatterSeries* marker_ = nullptr;
    QValueAxis* x_axis_ = nullptr;
    QValueAxis* y_axis_ = nullptr;
    QLabel* readout_ = nullptr;
    std::vector<Sample> samples_;
    std::vector<QLineSeries*> runs_;
    int run_count_ = 0;
    double y_min_ = 0.0;
    double y_max_ = 1.0;
    std::optional<int> hovered_;
};

}  // namespace offroad::gui

Q_DECLARE_METATYPE(std::optional<offroad::geo::XY>)
