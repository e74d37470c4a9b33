#pragma once
// The structure-aware raster of the DEM and land-cover fuzz targets: a FuzzedDataProvider picks
// a small GeoTIFF's band count, data type, colour interpretations (alpha among them), colour
// table, no-data value, block layout, compression, CRS and geotransform over the fuzz frame
// (fuzz::utm34s_frame), and its pixel values; the file is written to /vsimem/ with GDAL and may
// then be cut short or have a byte changed. fuzz/seeds/make_terrain_seeds.py writes inputs in
// this encoding (the order of the Consume calls below is that format: change both together).
// OFFROAD_FUZZ_DUMP=FILE writes each raster made to FILE as well (to triage a finding).

#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "fuzz_support.hpp"

namespace offroad::fuzz {

/// The data types a band may have, in the order the provider indexes them.
inline constexpr std::array<GDALDataType, 12> kFuzzTypes{
    GDT_Byte,    GDT_UInt16, GDT_Int16,  GDT_UInt32, GDT_Int32,    GDT_Float32,
    GDT_Float64, GDT_Int64,  GDT_UInt64, GDT_CInt16, GDT_CFloat32, GDT_CFloat64};
inline constexpr std::array<GDALColorInterp, 7> kFuzzInterps{
    GCI_Undefined, GCI_GrayIndex, GCI_PaletteIndex, GCI_RedBand,
    GCI_GreenBand, GCI_BlueBand,  GCI_AlphaBand};

/// Writes the raster the provider describes to /vsimem/<name> and returns its path ("" when GDAL
/// refuses to create it: then the input is simply not interesting). The file lives until the
/// returned object's destructor (VSIUnlink).
class FuzzedRaster {
  public:
    FuzzedRaster(FuzzedDataProvider& in, const std::string& name) : path_("/vsimem/" + name) {
        geo::ensure_gdal();
        const int bands = in.ConsumeIntegralInRange(1, 4);
        const GDALDataType type = kFuzzTypes[in.ConsumeIntegralInRange<std::size_t>(0, 11)];
        const int width = in.ConsumeIntegralInRange(1, 48);
        const int height = in.ConsumeIntegralInRange(1, 48);
        std::vector<GDALColorInterp> interp;
        for (int b = 0; b < bands; ++b)
            interp.push_back(kFuzzInterps[in.ConsumeIntegralInRange<std::size_t>(0, 6)]);
        const bool colour_table = in.ConsumeBool();
        const int nodata = in.ConsumeIntegralInRange(0, 4);  // none, 0, 255, -9999, NaN
        const int layout = in.ConsumeIntegralInRange(0, 3);  // strips, tiles, row strips, planar
        const int compress = in.ConsumeIntegralInRange(0, 2);
        const int crs = in.ConsumeIntegralInRange(0, 2);  // UTM 34S, WGS 84, none
        const int dx = in.ConsumeIntegralInRange(-300, 300);
        const int dy = in.ConsumeIntegralInRange(-300, 300);
        constexpr std::array<double, 6> kPixelM{0.5, 1.0, 5.0, 10.0, 30.0, 1e5};
        const double pixel_m = kPixelM[in.ConsumeIntegralInRange<std::size_t>(0, 5)];
        const bool rotated = in.ConsumeBool();
        const bool south_up = in.ConsumeBool();
        const int damage = in.ConsumeIntegralInRange(0, 7);  // 0: cut short, 1: a byte changed
        const std::uint32_t damage_at = in.ConsumeIntegral<std::uint32_t>();
        const std::uint8_t damage_byte = in.ConsumeIntegral<std::uint8_t>();
        const bool raw_values = in.ConsumeBool();  // bytes as the type's memory, or one a value
        const std::vector<std::uint8_t> pixels = in.ConsumeRemainingBytes<std::uint8_t>();

        std::vector<std::string> options;
        if (layout == 1) options = {"TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16"};
        if (layout == 2) options = {"BLOCKYSIZE=1"};
        if (layout == 3) options = {"INTERLEAVE=BAND"};
        if (compress == 1) options.push_back("COMPRESS=DEFLATE");
        if (compress == 2) options.push_back("COMPRESS=LZW");
        CPLStringList opts;
        for (const auto& o : options) opts.AddString(o.c_str());
        const std::string tmp = path_ + ".tmp";
        GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        GDALDataset* ds = gtiff->Create(tmp.c_str(), width, height, bands, type, opts.List());
        if (ds == nullptr) {
            geo::take_gdal_error();
            return;
        }
        // The fuzz frame is 200 m x 200 m from (364000, 6238000) in UTM 34S; about there in
        // WGS 84 (metres to degrees roughly, the warp does the rest).
        const geo::GridSpec& g = utm34s_frame().grid();
        std::array<double, 6> gt{g.origin_x + dx, pixel_m, 0.0, g.origin_y + dy, 0.0, -pixel_m};
        if (rotated) gt[2] = gt[4] = pixel_m * 0.1;
        if (south_up) {
            gt[3] = g.origin_y + dy - height * pixel_m;
            gt[5] = pixel_m;
        }
        OGRSpatialReference srs;
        if (crs == 1) {
            constexpr double kDegPerM = 1.0 / 111000.0;
            const auto ll = utm34s_frame().planning_to_wgs84(gt[0], gt[3]);
            gt = {ll ? ll->x : 20.5,  gt[1] * kDegPerM, gt[2] * kDegPerM,
                  ll ? ll->y : -34.0, gt[4] * kDegPerM, gt[5] * kDegPerM};
            srs.importFromEPSG(4326);
        } else if (crs == 0) {
            srs.importFromEPSG(32734);
        }
        ds->SetGeoTransform(gt.data());
        if (crs != 2) ds->SetSpatialRef(&srs);
        const int size = GDALGetDataTypeSizeBytes(type);
        const std::size_t count =
            static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        for (int b = 1; b <= bands; ++b) {
            GDALRasterBand* band = ds->GetRasterBand(b);
            band->SetColorInterpretation(interp[static_cast<std::size_t>(b - 1)]);
            if (b == 1 && colour_table) {
                GDALColorTable table;
                for (int i = 0; i < 256; i += 5) {
                    const GDALColorEntry e{static_cast<short>(i), 0, static_cast<short>(255 - i),
                                           255};
                    table.SetColorEntry(i, &e);
                }
                band->SetColorTable(&table);  // GTiff refuses it unless Byte/UInt16: fine
            }
            constexpr std::array<double, 4> kNoData{0.0, 255.0, -9999.0, 0.0};
            if (nodata == 4)
                band->SetNoDataValue(std::numeric_limits<double>::quiet_NaN());
            else if (nodata > 0)
                band->SetNoDataValue(kNoData[static_cast<std::size_t>(nodata - 1)]);
            std::vector<std::uint8_t> raw(count * static_cast<std::size_t>(size), 0);
            if (!pixels.empty()) {
                if (raw_values) {
                    for (std::size_t i = 0; i < raw.size(); ++i)
                        raw[i] = pixels[(i + static_cast<std::size_t>(b) * 7) % pixels.size()];
                    (void)band->RasterIO(GF_Write, 0, 0, width, height, raw.data(), width, height,
                                         type, 0, 0, nullptr);
                } else {
                    std::vector<double> v(count);
                    for (std::size_t i = 0; i < count; ++i)
                        v[i] = pixels[(i + static_cast<std::size_t>(b) * 7) % pixels.size()];
                    (void)band->RasterIO(GF_Write, 0, 0, width, height, v.data(), width, height,
                                         GDT_Float64, 0, 0, nullptr);
                }
            }
        }
        GDALClose(ds);
        geo::take_gdal_error();
        // Copy the file's bytes, damaged as chosen, to the path the loaders open.
        vsi_l_offset length = 0;
        GByte* bytes = VSIGetMemFileBuffer(tmp.c_str(), &length, FALSE);
        std::vector<GByte> file(bytes, bytes + length);
        VSIUnlink(tmp.c_str());
        if (!file.empty() && damage == 0) file.resize(damage_at % file.size());
        if (!file.empty() && damage == 1) file[damage_at % file.size()] = damage_byte;
        VSILFILE* out = VSIFOpenL(path_.c_str(), "wb");
        if (out == nullptr) return;
        VSIFWriteL(file.data(), 1, file.size(), out);
        VSIFCloseL(out);
        written_ = true;
        // Triage: OFFROAD_FUZZ_DUMP=FILE keeps a copy of the raster to look at with gdalinfo.
        if (const char* dump = std::getenv("OFFROAD_FUZZ_DUMP"); dump != nullptr)
            if (VSILFILE* d = VSIFOpenL(dump, "wb"); d != nullptr) {
                VSIFWriteL(file.data(), 1, file.size(), d);
                VSIFCloseL(d);
            }
    }
    ~FuzzedRaster() { VSIUnlink(path_.c_str()); }
    FuzzedRaster(const FuzzedRaster&) = delete;
    FuzzedRaster& operator=(const FuzzedRaster&) = delete;

    /// The file's path, or "" when nothing was written.
    std::string path() const { return written_ ? path_ : std::string(); }

  private:
    std::string path_;
    bool written_ = false;
};

}  // namespace offroad::fuzz
