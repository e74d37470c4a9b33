#include "gui/layers_dock.hpp"

#include <cmath>
#include <string_view>
#include <vector>

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include "map/map_canvas.hpp"
#include "offroad/map/crossings.hpp"

namespace offroad::gui {

namespace {
QIcon swatch(const QColor& c) {
    QPixmap pm(14, 14);
    pm.fill(c);
    return QIcon(pm);
}
QString className(map::FeatureClass c) {
    switch (c) {
        case map::FeatureClass::trail:
            return QObject::tr("Trail");
        case map::FeatureClass::road:
            return QObject::tr("Road");
        case map::FeatureClass::obstacle:
            return QObject::tr("Obstacle (building)");
        case map::FeatureClass::water:
            return QObject::tr("Water");
        case map::FeatureClass::tree:
            return QObject::tr("Tree");
        case map::FeatureClass::restricted:
            return QObject::tr("Restricted (keep-out)");
        case map::FeatureClass::passable:
            return QObject::tr("Passable");
        case map::FeatureClass::ground:
            return QObject::tr("Ground cover");
        case map::FeatureClass::rail_motorway:
            return QObject::tr("Railway or motorway");
    }
    return {};
}
QString groundName(map::CellClass c) {
    switch (c) {
        case map::CellClass::free:
            return QObject::tr("Open ground");
        case map::CellClass::forest:
            return QObject::tr("Forest");
        case map::CellClass::scrub:
            return QObject::tr("Scrub");
        case map::CellClass::grass:
            return QObject::tr("Grass, crop");
        case map::CellClass::wetland:
            return QObject::tr("Wetland");
        case map::CellClass::loose:
            return QObject::tr("Sand, scree");
        case map::CellClass::rock:
            return QObject::tr("Bare rock");
        case map::CellClass::built:
            return QObject::tr("Built-up");
        case map::CellClass::steep:
            return QObject::tr("Too steep");
        case map::CellClass::ford:
            return QObject::tr("Ford");
        case map::CellClass::barrier:
            return QObject::tr("Railway, motorway");
        default:
            return QString::fromStdString(std::string(map::to_string(c)));
    }
}
}  // namespace

LayersDock::LayersDock(Session& session, mapview::MapCanvas& canvas, QWidget* parent)
    : QWidget(parent), session_(session), canvas_(canvas) {
    auto* layout = new QVBoxLayout(this);
    table_ = new QTableWidget(0, 3);
    table_->setObjectName("layerTable");
    table_->setHorizontalHeaderLabels({tr("Layer"), tr("Features"), tr("Class")});
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    table_->verticalHeader()->setVisible(false);
    table_->setMinimumWidth(320);
    table_->setTextElideMode(Qt::ElideRight);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setToolTip(tr("Vector layers: classified by their tags, or forced to a class"));
    layout->addWidget(table_, 1);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("&Add layer…"));
    auto* remove = new QPushButton(tr("&Remove"));
    remove->setToolTip(tr("Remove the selected layer from the map"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    layout->addLayout(buttons);
    connect(add, &QPushButton::clicked, this, &LayersDock::addLayerRequested);
    connect(remove, &QPushButton::clicked, this, [this] {
        const int r = table_->currentRow();
        QList<LayerSpec> layers = session_.layers();
        if (r < 0 || r >= layers.size()) return;
        layers.removeAt(r);
        session_.setLayers(layers);
    });

    auto* legend = new QGroupBox(tr("Legend (show/hide)"));
    auto* ll = new QVBoxLayout(legend);
    for (int i = 0; i < map::kFeatureClassCount; ++i) {
        const auto cls = static_cast<map::FeatureClass>(i);
        auto* cb = new QCheckBox(className(cls));
        cb->setIcon(swatch(mapview::MapCanvas::classColour(cls)));
        cb->setChecked(canvas_.classVisible(cls));
        cb->setObjectName(QStringLiteral("legend_%1")
                              .arg(QString::fromStdString(std::string(map::to_string(cls)))));
        connect(cb, &QCheckBox::toggled, this,
                [this, cls](bool on) { canvas_.setClassVisible(cls, on); });
        ll->addWidget(cb);
    }
    layout->addWidget(legend);

    auto* ov = new QGroupBox(tr("Intermediate map"));
    auto* ol = new QVBoxLayout(ov);
    overlay_ = new QCheckBox(tr("Show the class &overlay"));
    overlay_->setObjectName("classOverlayToggle");
    overlay_->setToolTip(tr("The planning grid's cell classes as a semi-transparent overlay"));
    overlay_->setChecked(canvas_.classOverlayVisible());
    connect(overlay_, &QCheckBox::toggled, this,
            [this](bool on) { canvas_.setClassOverlayVisible(on); });
    ol->addWidget(overlay_);
    auto* oh = new QHBoxLayout;
    oh->addWidget(new QLabel(tr("Opacity:")));
    opacity_ = new QSlider(Qt::Horizontal);
    opacity_->setRange(0, 100);
    opacity_->setValue(50);
    opacity_->setToolTip(tr("Opacity of the class overlay"));
    connect(opacity_, &QSlider::valueChanged, this,
            [this](int v) { canvas_.setClassOverlayOpacity(v / 100.0); });
    oh->addWidget(opacity_);
    ol->addLayout(oh);
    ol->addWidget(buildGroundLegend());
    ol->addWidget(buildStructureLegend());
    layout->addWidget(ov);
    layout->addWidget(buildTerrainBox());

    connect(&session_, &Session::mapLoaded, this, &LayersDock::refresh);
    connect(&session_, &Session::terrainChanged, this, &LayersDock::refresh);
    refresh();
}

namespace {

/// One legend entry: its swatch colour (alpha 0: white, "none"), text and object name.
struct LegendEntry {
    map::Rgba rgba;
    QString text;
    QString name;
};

/// A grid of swatches and texts, two entries per line.
QWidget* legendGrid(const std::vector<LegendEntry>& entries, const QString& tool_tip) {
    auto* w = new QWidget;
    auto* grid = new QGridLayout(w);
    grid->setContentsMargins(0, 0, 0, 0);
    int i = 0;
    for (const auto& e : entries) {
        QPixmap pm(14, 14);
        pm.fill(e.rgba.a == 0 ? QColor(255, 255, 255) : QColor(e.rgba.r, e.rgba.g, e.rgba.b));
        auto* icon = new QLabel;
        icon->setPixmap(pm);
        auto* l = new QLabel(e.text);
        l->setObjectName(e.name);
        grid->addWidget(icon, i / 2, (i % 2) * 2);
        grid->addWidget(l, i / 2, (i % 2) * 2 + 1);
        ++i;
    }
    w->setToolTip(tool_tip);
    return w;
}

QString objectSuffix(std::string_view name) {
    return QString::fromStdString(std::string(name));
}

}  // namespace

QWidget* LayersDock::buildGroundLegend() {
    // The classes the overlay shows for ground, fords and barriers (cell_colour).
    std::vector<LegendEntry> entries;
    for (const map::CellClass c :
         {map::CellClass::free, map::CellClass::forest, map::CellClass::scrub,
          map::CellClass::grass, map::CellClass::wetland, map::CellClass::loose,
          map::CellClass::rock, map::CellClass::built, map::CellClass::steep, map::CellClass::ford,
          map::CellClass::barrier})
        entries.push_back({map::cell_colour(c), groundName(c),
                           QStringLiteral("groundLegend_%1").arg(objectSuffix(map::to_string(c)))});
    return legendGrid(entries,
                      tr("Ground classes of the class overlay (from land cover and ground-cover "
                         "tags); steep: steeper than the vehicle's slope limit, blocked"));
}

QWidget* LayersDock::buildStructureLegend() {
    std::vector<LegendEntry> entries;
    for (const auto& [k, text] : {std::pair{map::StructureKind::bridge, tr("Bridge")},
                                  {map::StructureKind::tunnel, tr("Tunnel, passage")},
                                  {map::StructureKind::level_crossing, tr("Level crossing")},
                                  {map::StructureKind::ford, tr("Ford (crossed)")},
                                  {map::StructureKind::gate, tr("Gate (open)")},
                                  {map::StructureKind::barrier, tr("Barrier (closed)")}})
        entries.push_back(
            {map::structure_colour(k), text,
             QStringLiteral("structureLegend_%1").arg(objectSuffix(map::to_string(k)))});
    return legendGrid(entries,
                      tr("Crossings the class overlay draws over the cells: bridge, tunnel, "
                         "level-crossing and ford decks the vehicle may use, barrier nodes on ways "
                         "(open gates, closing bollards and the like)"));
}

QWidget* LayersDock::buildTerrainBox() {
    auto* box = new QGroupBox(tr("Terrain (elevation)"));
    auto* tl = new QVBoxLayout(box);
    terrain_label_ = new QLabel(tr("No DEM: File ▸ Add Elevation, or drop one on the map"));
    terrain_label_->setObjectName("terrainLabel");
    terrain_label_->setWordWrap(true);
    tl->addWidget(terrain_label_);
    auto row = [&](QCheckBox*& toggle, QSlider*& opacity, const QString& text, const QString& name,
                   const QString& tip, bool on, double value, auto set_visible, auto set_opacity) {
        toggle = new QCheckBox(text);
        toggle->setObjectName(name);
        toggle->setToolTip(tip);
        toggle->setChecked(on);
        connect(toggle, &QCheckBox::toggled, this, set_visible);
        tl->addWidget(toggle);
        auto* h = new QHBoxLayout;
        h->addWidget(new QLabel(tr("Opacity:")));
        opacity = new QSlider(Qt::Horizontal);
        opacity->setObjectName(name + "Opacity");
        opacity->setRange(0, 100);
        opacity->setValue(int(std::lround(value * 100)));
        opacity->setToolTip(tr("Opacity of the layer"));
        connect(opacity, &QSlider::valueChanged, this,
                [set_opacity](int v) { set_opacity(v / 100.0); });
        h->addWidget(opacity);
        tl->addLayout(h);
    };
    row(
        hillshade_, hillshade_opacity_, tr("Show the &hillshade"), "hillshadeToggle",
        tr("Shaded relief of the DEM (GDAL hillshade, light from the north-west)"),
        canvas_.hillshadeVisible(), 0.8, [this](bool on) { canvas_.setHillshadeVisible(on); },
        [this](double o) { canvas_.setHillshadeOpacity(o); });
    row(
        slope_, slope_opacity_, tr("Show ground over the &slope limit"), "slopeToggle",
        tr("DEM pixels steeper than the vehicle's slope limit (Vehicle & planner dock)"),
        canvas_.slopeOverlayVisible(), 0.6, [this](bool on) { canvas_.setSlopeOverlayVisible(on); },
        [this](double o) { canvas_.setSlopeOverlayOpacity(o); });
    return box;
}

void LayersDock::refresh() {
    const TerrainFiles files = session_.terrainFiles();
    const auto t = session_.terrain();
    QStringList parts;
    if (t)
        parts << tr("DEM %1: %2 × %3 pixels of %4 m")
                     .arg(QFileInfo(files.dem).fileName())
                     .arg(t->width())
                     .arg(t->height())
                     .arg(t->pixel_m(), 0, 'f', 1);
    else
        parts << tr("No DEM: File ▸ Add Elevation, or drop one on the map");
    if (!files.landcover.isEmpty())
        parts << tr("Land cover %1").arg(QFileInfo(files.landcover).fileName());
    terrain_label_->setText(parts.join("\n"));

    const auto& status = session_.layerStatus();
    table_->setRowCount(static_cast<int>(status.size()));
    for (int r = 0; r < static_cast<int>(status.size()); ++r) {
        const auto& st = status[static_cast<std::size_t>(r)];
        auto* name =
            new QTableWidgetItem(QFileInfo(st.spec.path).completeBaseName());  // suffix in the tip
        name->setToolTip(st.spec.path + (st.warning.isEmpty() ? QString() : "\n" + st.warning));
        if (!st.warning.isEmpty()) name->setForeground(QColor(200, 100, 0));
        table_->setItem(r, 0, name);
        int total = 0;
        QStringList parts;
        for (int c = 0; c < map::kFeatureClassCount; ++c) {
            total += st.features[static_cast<std::size_t>(c)];
            if (st.features[static_cast<std::size_t>(c)] > 0)
                parts << QStringLiteral("%1 %2")
                             .arg(st.features[static_cast<std::size_t>(c)])
                             .arg(QString::fromStdString(
                                 std::string(map::to_string(static_cast<map::FeatureClass>(c)))));
        }
        auto* count = new QTableWidgetItem(st.warning.isEmpty() ? QString::number(total)
                                                                : tr("%1 (!)").arg(total));
        count->setToolTip(
            parts.join(", ") +
            (st.unclassified ? tr("; %1 unclassified").arg(st.unclassified) : QString()) +
            (st.warning.isEmpty() ? QString() : "\n" + st.warning));
        table_->setItem(r, 1, count);
        auto* combo = new QComboBox;
        combo->addItem(tr("Auto (tags)"), -1);
        for (int c = 0; c < map::kFeatureClassCount; ++c)
            combo->addItem(
                swatch(mapview::MapCanvas::classColour(static_cast<map::FeatureClass>(c))),
                className(static_cast<map::FeatureClass>(c)), c);
        combo->setCurrentIndex(
            st.spec.forced_class ? combo->findData(static_cast<int>(*st.spec.forced_class)) : 0);
        combo->setToolTip(tr("Class of this layer's features: auto-classified by tags, or forced"));
        connect(combo, &QComboBox::currentIndexChanged, this, [this, r, combo] {
            QList<LayerSpec> layers = session_.layers();
            if (r >= layers.size()) return;
            const int v = combo->currentData().toInt();
            layers[r].forced_class =
                v < 0 ? std::nullopt : std::optional(static_cast<map::FeatureClass>(v));
            session_.setLayers(layers);
        });
        table_->setCellWidget(r, 2, combo);
    }
}

}  // namespace offroad::gui
