#pragma once
// Terrain layers of the map canvas: the DEM's hillshade (GDAL's DEM processing) and the slope
// overlay (terrain slope over the vehicle's limit), each a QImage in the warped DEM's pixels drawn
// by a TerrainImageItem whose transform maps DEM pixels to raster pixels (scene coordinates).

#include <QGraphicsItem>
#include <QImage>
#include <QPainter>
#include <QString>
#include <QTransform>

#include "offroad/geo/frame.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::mapview {

/// The hillshade of the terrain's warped elevation raster (GDALDEMProcessing "hillshade",
/// azimuth 315°, altitude 45°, edges computed) as an opaque grey image, transparent where the
/// DEM has no data; the image is at most max_side pixels on its longer side (the DEM averaged
/// down when larger). A null image and *error (one line) when GDAL fails.
QImage hillshadeImage(const terrain::Terrain& terrain, QString* error = nullptr,
                      int max_side = 4096);

/// The slope overlay: DEM pixels whose Horn slope exceeds limit_deg in colour, the rest
/// transparent. *marked (optional) = the number of pixels over the limit.
QImage slopeImage(const terrain::Terrain& terrain, double limit_deg, QColor colour,
                  int* marked = nullptr);

/// DEM pixel (u = column, v = row, (0,0) = its north-west corner) -> raster pixel (scene)
/// transform: an affine least-squares fit on a lattice of exactly transformed points (identity
/// if none transforms). width/height: the image's size (it may be smaller than the DEM's).
QTransform fitTerrainToScene(const terrain::Terrain& terrain, const geo::PlanningFrame& frame,
                             int image_width, int image_height);

/// A QImage drawn over its own pixel rectangle (0, 0, w, h), smoothly scaled, with a composition
/// mode (the hillshade is overlay-blended with the raster under it).
class TerrainImageItem : public QGraphicsItem {
  public:
    explicit TerrainImageItem(QPainter::CompositionMode mode = QPainter::CompositionMode_SourceOver,
                              QGraphicsItem* parent = nullptr);
    void setImage(QImage image);
    const QImage& image() const { return image_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    QImage image_;
    QPainter::CompositionMode mode_;
};

}  // namespace offroad::mapview
