// offroad-landcover-synth: a stand-in land-cover raster with ESA WorldCover codes, made from an
// RGB orthophoto by simple colour rules, for maps that have no real land-cover product (the
// Swellendam test data). It is NOT a land-cover classification: it only gives the planner's
// land-cover path real-looking input (forest blocks, open fields, dams) to run on.

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <cpl_conv.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

namespace {

const char* kUsage =
    "usage: offroad-landcover-synth ORTHO.tif OUT.tif [--pixel-m M]\n"
    "\n"
    "Reads the RGB(A) orthophoto decimated to M metres (default 10, like ESA WorldCover) with one\n"
    "averaging RasterIO and writes a byte GeoTIFF in the ortho's CRS with ESA WorldCover codes\n"
    "(0 = no data where the alpha band is 0). Each pixel is classified by its mean colour:\n"
    "  V = (R + G + B) / 3 (brightness), ExG = (2G - R - B) / (R + G + B) (excess green)\n"
    "  80 water       V < 62 and ExG < 0.035    (dark, not green: farm dams, the river)\n"
    "  30 grassland   ExG >= 0.045              (green: pasture, crops, lawns)\n"
    "  10 tree cover  V < 86                    (dark, little green: plantations, bush)\n"
    "  20 shrubland   V < 110                   (mid-bright, little green: fynbos)\n"
    "  60 bare        otherwise                 (bright: tracks, soil, roofs, yards)\n"
    "Rules are tried in that order. Colour alone separates these classes only roughly (the\n"
    "plantations differ from fynbos mostly by being darker).\n"
    "This is a stand-in for tests and demos, not a land-cover product.\n";

constexpr std::uint8_t kNoData = 0;

/// The ESA WorldCover code of one mean colour (see kUsage for the rules).
std::uint8_t classify(int r, int g, int b) {
    const int sum = r + g + b;
    if (sum == 0) return 60;
    const double v = sum / 3.0;
    const double exg = (2.0 * g - r - b) / sum;
    if (v < 62.0 && exg < 0.035) return 80;
    if (exg >= 0.045) return 30;
    if (v < 86.0) return 10;
    if (v < 110.0) return 20;
    return 60;
}

/// Ground size of a pixel (x, y) in metres at the raster's centre.
std::array<double, 2> pixel_metres(GDALDataset& ds, const std::array<double, 6>& gt) {
    const OGRSpatialReference* srs = ds.GetSpatialRef();
    if (srs != nullptr && srs->IsGeographic()) {
        const double lat = gt[3] + gt[5] * ds.GetRasterYSize() / 2.0;
        const double rad = lat * 3.14159265358979323846 / 180.0;
        return {std::abs(gt[1]) * 111320.0 * std::cos(rad), std::abs(gt[5]) * 110574.0};
    }
    const double unit = srs != nullptr ? srs->GetLinearUnits() : 1.0;
    return {std::abs(gt[1]) * unit, std::abs(gt[5]) * unit};
}

/// The ESA WorldCover legend colours as the output's colour table.
void set_colours(GDALRasterBand& band) {
    GDALColorTable table;
    const std::array<std::array<short, 4>, 6> colours{{{0, 0, 0, 0},
                                                       {10, 0, 100, 0},
                                                       {20, 255, 187, 34},
                                                       {30, 255, 255, 76},
                                                       {60, 180, 180, 180},
                                                       {80, 0, 100, 200}}};
    for (const auto& c : colours) {
        const GDALColorEntry e{c[1], c[2], c[3], static_cast<short>(c[0] == 0 ? 0 : 255)};
        table.SetColorEntry(c[0], &e);
    }
    band.SetColorTable(&table);
}

struct Args {
    std::string ortho, out;
    double pixel_m = 10.0;
};

int run(const Args& a) {
    const auto t0 = std::chrono::steady_clock::now();
    GDALAllRegister();
    std::unique_ptr<GDALDataset> in(GDALDataset::Open(a.ortho.c_str(), GDAL_OF_RASTER));
    std::array<double, 6> gt{};
    if (!in || in->GetRasterCount() < 3 || in->GetGeoTransform(gt.data()) != CE_None ||
        in->GetSpatialRef() == nullptr) {
        std::fprintf(stderr, "offroad-landcover-synth: %s: not a georeferenced RGB raster\n",
                     a.ortho.c_str());
        return 2;
    }
    const int w = in->GetRasterXSize(), h = in->GetRasterYSize();
    const auto m = pixel_metres(*in, gt);
    const int ow = std::max(1, static_cast<int>(std::lround(w * m[0] / a.pixel_m)));
    const int oh = std::max(1, static_cast<int>(std::lround(h * m[1] / a.pixel_m)));
    const bool alpha = in->GetRasterCount() >= 4 &&
                       in->GetRasterBand(4)->GetColorInterpretation() == GCI_AlphaBand;
    const int nb = alpha ? 4 : 3;
    std::array<int, 4> bands{1, 2, 3, 4};
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(ow) * oh * nb);
    GDALRasterIOExtraArg extra;
    INIT_RASTERIO_EXTRA_ARG(extra);
    extra.eResampleAlg = GRIORA_Average;
    if (in->RasterIO(GF_Read, 0, 0, w, h, rgba.data(), ow, oh, GDT_Byte, nb, bands.data(), nb,
                     static_cast<GSpacing>(ow) * nb, 1, &extra) != CE_None) {
        std::fprintf(stderr, "offroad-landcover-synth: %s: read failed: %s\n", a.ortho.c_str(),
                     CPLGetLastErrorMsg());
        return 2;
    }
    std::vector<std::uint8_t> codes(static_cast<std::size_t>(ow) * oh);
    std::array<std::size_t, 256> counts{};
    for (std::size_t i = 0; i < codes.size(); ++i) {
        const std::uint8_t* p = &rgba[i * nb];
        codes[i] = alpha && p[3] == 0 ? kNoData : classify(p[0], p[1], p[2]);
        ++counts[codes[i]];
    }
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    char** co = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
    std::unique_ptr<GDALDataset> out(gtiff->Create(a.out.c_str(), ow, oh, 1, GDT_Byte, co));
    CSLDestroy(co);
    if (!out) {
        std::fprintf(stderr, "offroad-landcover-synth: %s: cannot create\n", a.out.c_str());
        return 2;
    }
    std::array<double, 6> ogt{gt[0], gt[1] * w / ow, gt[2], gt[3], gt[4], gt[5] * h / oh};
    out->SetGeoTransform(ogt.data());
    out->SetSpatialRef(in->GetSpatialRef());
    GDALRasterBand* band = out->GetRasterBand(1);
    band->SetNoDataValue(kNoData);
    set_colours(*band);
    if (band->RasterIO(GF_Write, 0, 0, ow, oh, codes.data(), ow, oh, GDT_Byte, 0, 0, nullptr) !=
        CE_None) {
        std::fprintf(stderr, "offroad-landcover-synth: %s: write failed\n", a.out.c_str());
        return 2;
    }
    out.reset();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %d x %d px of %.1f m x %.1f m in %.2f s;", a.out.c_str(), ow, oh,
                m[0] * w / ow, m[1] * h / oh, s);
    for (const int c : {0, 10, 20, 30, 60, 80})
        std::printf(" %d: %.1f %%", c, 100.0 * counts[c] / static_cast<double>(codes.size()));
    std::printf("\n");
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Args a;
    std::vector<std::string> pos;
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--help" || s == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (s == "--pixel-m" && i + 1 < argc) {
            char* end = nullptr;
            a.pixel_m = std::strtod(argv[++i], &end);
            if (*end != '\0' || !(a.pixel_m > 0.0)) {
                std::fprintf(stderr,
                             "offroad-landcover-synth: --pixel-m %s: not a positive "
                             "number\n",
                             argv[i]);
                return 2;
            }
            continue;
        }
        pos.push_back(s);
    }
    if (pos.size() != 2) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    a.ortho = pos[0];
    a.out = pos[1];
    return run(a);
}
