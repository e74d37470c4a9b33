#pragma once
// LayersDock: the map's vector layers with a per-layer class override (auto by tags or forced),
// the legend of feature classes with their visibility, the intermediate-map class overlay
// toggle and opacity with the legend of its ground classes, and the terrain layers (hillshade,
// slope over the vehicle's limit) with their toggles and opacities.

#include <QWidget>

#include "gui/session.hpp"

class QCheckBox;
class QLabel;
class QSlider;
class QTableWidget;

namespace offroad::mapview {
class MapCanvas;
}

namespace offroad::gui {

class LayersDock : public QWidget {
    Q_OBJECT
  public:
    LayersDock(Session& session, mapview::MapCanvas& canvas, QWidget* parent = nullptr);
    QTableWidget* layerTable() const { return table_; }
    QCheckBox* overlayToggle() const { return overlay_; }
    QCheckBox* hillshadeToggle() const { return hillshade_; }
    QCheckBox* slopeToggle() const { return slope_; }
    QSlider* hillshadeOpacity() const { return hillshade_opacity_; }

  signals:
    void addLayerRequested();

  private:
    void refresh();
    QWidget* buildTerrainBox();
    QWidget* buildGroundLegend();
    /// The structures the overlay draws over the cells (map::structure_colour), two per line.
    QWidget* buildStructureLegend();

    Session& session_;
    mapview::MapCanvas& canvas_;
    QTableWidget* table_ = nullptr;
    QCheckBox* overlay_ = nullptr;
    QSlider* opacity_ = nullptr;
    QCheckBox* hillshade_ = nullptr;
    QSlider* hillshade_opacity_ = nullptr;
    QCheckBox* slope_ = nullptr;
    QSlider* slope_opacity_ = nullptr;
    QLabel* terrain_label_ = nullptr;
};

}  // namespace offroad::gui
