#include "offroad/map/grid_writer.hpp"

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal_priv.h>

#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::map {

using common::InputError;

namespace {

/// Turns GDAL's side-car files (PAM) on for this thread while alive: ensure_gdal turns them off
/// so that nothing is written next to the user's data, but the class names of our own output
/// live in one (<file>.aux.xml, which GIS read).
class PamOnThisThread {
  public:
    PamOnThisThread()
        : previous_(CPLGetThreadLocalConfigOption("GDAL_PAM_ENABLED", nullptr) != nullptr
                        ? std::optional<std::string>(
                              CPLGetThreadLocalConfigOption("GDAL_PAM_ENABLED", nullptr))
                        : std::nullopt) {
        CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", "YES");
    }
    ~PamOnThisThread() {
        CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", previous_ ? previous_->c_str() : nullptr);
    }
    PamOnThisThread(const PamOnThisThread&) = delete;
    PamOnThisThread& operator=(const PamOnThisThread&) = delete;

  private:
    std::optional<std::string> previous_;
};

}  // namespace

/// Gives a band its category names (entry i: name(i)) and, for band 1 (GeoTIFF keeps a colour
/// table only there), its colour table (entry i: colour(i)).
template <class Colour, class Name>
void label_band(GDALRasterBand* band, int count, Colour colour, Name name, const char* what) {
    GDALColorTable table;
    CPLStringList names;
    for (int i = 0; i < count; ++i) {
        const Rgba rgba = colour(i);
        const GDALColorEntry entry{rgba.r, rgba.g, rgba.b, rgba.a};
        table.SetColorEntry(i, &entry);
        names.AddString(std::string(name(i)).c_str());
    }
    if (band->GetBand() == 1) {
        band->SetColorTable(&table);
        band->SetColorInterpretation(GCI_PaletteIndex);
    }
    band->SetCategoryNames(names.List());
    band->SetDescription(what);
}

void write_grid_geotiff(const IntermediateMap& map, const geo::PlanningFrame& frame,
                        const std::string& path, const std::vector<MapStructure>* structures) {
    geo::ensure_gdal();
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    if (driver == nullptr) throw InputError(path + ": GDAL has no GTiff driver");
    const std::filesystem::path target(path);
    const std::filesystem::path tmp = target.string() + ".tmp-" + std::to_string(::getpid());
    CPLStringList options;
    options.SetNameValue("TILED", "YES");
    options.SetNameValue("COMPRESS", "DEFLATE");
    options.SetNameValue("BIGTIFF", "IF_SAFER");
    options.SetNameValue("INTERLEAVE", "BAND");  // a reader of the class band reads only it
    const auto& g = map.grid();
    {
        const PamOnThisThread pam;  // until the dataset is closed (it writes the side-car then)
        struct Closer {
            void operator()(GDALDataset* ds) const { GDALClose(ds); }
        };
        geo::take_gdal_error();
        std::unique_ptr<GDALDataset, Closer> ds(driver->Create(tmp.c_str(), g.width, g.height,
                                                               structures != nullptr ? 2 : 1,
                                                               GDT_Byte, options.List()));
        if (!ds) throw InputError(path + ": cannot be created (" + geo::take_gdal_error() + ")");
        double gt[6] = {g.origin_x, g.cell_size_m, 0.0, g.origin_y, 0.0, -g.cell_size_m};
        ds->SetGeoTransform(gt);
        ds->SetSpatialRef(&frame.crs());
        GDALRasterBand* band = ds->GetRasterBand(1);
        label_band(
            band, kCellClassCount, [](int i) { return cell_colour(static_cast<CellClass>(i)); },
            [](int i) { return to_string(static_cast<CellClass>(i)); }, "cell class");
        GDALRasterBand* sband = structures != nullptr ? ds->GetRasterBand(2) : nullptr;
        if (sband != nullptr)
            label_band(
                sband, kStructureKindCount,
                [](int i) { return structure_colour(static_cast<StructureKind>(i)); },
                [](int i) { return to_string(static_cast<StructureKind>(i)); }, "structure");
        const auto cells = map.cells();
        constexpr int kStrip = 256;
        std::vector<std::uint8_t> codes;
        for (int r = 0; r < g.height; r += kStrip) {
            const int rows = std::min(kStrip, g.height - r);
            auto* data = const_cast<std::uint8_t*>(cells.data() + map.index(0, r));
            bool ok = band->RasterIO(GF_Write, 0, r, g.width, rows, data, g.width, rows, GDT_Byte,
                                     0, 0, nullptr) == CE_None;
            if (ok && sband != nullptr) {
                codes.resize(static_cast<std::size_t>(g.width) * rows);
                paint_structures(*structures, {0, r, g.width, r + rows}, g.cell_size_m, codes);
                ok = sband->RasterIO(GF_Write, 0, r, g.width, rows, codes.data(), g.width, rows,
                                     GDT_Byte, 0, 0, nullptr) == CE_None;
                sband->FlushCache();
            }
            if (!ok) {
                const std::string why = geo::take_gdal_error();
                ds.reset();
                std::filesystem::remove(tmp);
                throw InputError(path + ": write failed (" + why + ")");
            }
            band->FlushCache();  // one tile row at a time: keeps the block cache small
        }
        ds->FlushCache();
        if (const std::string why = geo::take_gdal_error(); !why.empty()) {
            ds.reset();
            std::filesystem::remove(tmp);
            throw InputError(path + ": write failed (" + why + ")");
        }
    }
    // GDAL keeps the category names in a side-car file (PAM, <file>.aux.xml) named after the
    // temporary file: it moves with the raster, and a stale one of an earlier write goes.
    const std::filesystem::path tmp_aux = tmp.string() + ".aux.xml";
    const std::filesystem::path target_aux = target.string() + ".aux.xml";
    std::error_code ec;
    std::filesystem::rename(tmp, target, ec);
    if (ec) {
        std::filesystem::remove(tmp);
        std::filesystem::remove(tmp_aux, ec);
        throw InputError(path + ": cannot be written (" + ec.message() + ")");
    }
    if (std::filesystem::exists(tmp_aux)) {
        std::filesystem::rename(tmp_aux, target_aux, ec);
        if (ec)
            throw InputError(target_aux.string() + ": cannot be written (" + ec.message() + ")");
    } else {
        std::filesystem::remove(target_aux, ec);
    }
}

}  // namespace offroad::map
