#pragma once
// LayersDock: the map's vector layers with a per-layer class override (auto by tags or forced),
// the legend of feature classes with their visibility, and the intermediate-map class overlay
// toggle and opacity.

#include <QWidget>

#include "gui/session.hpp"

class QCheckBox;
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

signals:
    void addLayerRequested();

private:
    void refresh();

    Session& session_;
    mapview::MapCanvas& canvas_;
    QTableWidget* table_ = nullptr;
    QCheckBox* overlay_ = nullptr;
    QSlider* opacity_ = nullptr;
};

}  // namespace offroad::gui
