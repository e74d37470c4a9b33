#!/usr/bin/env python3
"""Writes the seed inputs of fuzz_dem and fuzz_landcover (fuzz/seeds/terrain_*.bin): byte strings
that FuzzedDataProvider decodes, through fuzz/fuzz_terrain_input.hpp, into well-formed rasters:
one-band DEMs and land covers, with an alpha band, with a colour table, signed codes, WGS 84,
tiles, compression, and the refused multi-band colour images. It mirrors the provider (LLVM 14's
FuzzedDataProvider.h): integers are taken from the end of the data, most significant byte first,
as many bytes as the range needs, then reduced modulo the range; ConsumeRemainingBytes takes the
front. Keep the order of the fields below the harness's. Run from anywhere; writes next to itself.
"""
import os

TYPES = ["Byte", "UInt16", "Int16", "UInt32", "Int32", "Float32", "Float64", "Int64", "UInt64",
         "CInt16", "CFloat32", "CFloat64"]
INTERPS = ["undefined", "grey", "palette", "red", "green", "blue", "alpha"]
PIXEL_M = [0.5, 1.0, 5.0, 10.0, 30.0, 1e5]


class Encoder:
    def __init__(self):
        self.tail = []  # bytes in the order the provider consumes them

    def integer(self, value, lo, hi, size=4):
        rng = hi - lo
        n = 0
        while n < size and (rng >> (8 * n)) > 0:
            n += 1
        r = value - lo
        assert 0 <= r <= rng
        self.tail += [(r >> (8 * (n - 1 - k))) & 0xFF for k in range(n)]

    def boolean(self, value):
        self.integer(1 if value else 0, 0, 255, 1)

    def data(self, front):
        return bytes(front) + bytes(reversed(self.tail))


def raster(first_bool, bands, type_name, interps, values, size=48, colour_table=False,
           nodata=0, layout=0, compress=0, crs=0, dx=-10, dy=10, pixel_m=5.0, raw=False):
    e = Encoder()
    e.boolean(first_bool)  # fuzz_dem: allow a partial cover; fuzz_landcover: the ESA preset
    e.integer(bands, 1, 4)
    e.integer(TYPES.index(type_name), 0, 11, 8)
    e.integer(size, 1, 48)
    e.integer(size, 1, 48)
    for name in interps:
        e.integer(INTERPS.index(name), 0, 6, 8)
    e.boolean(colour_table)
    e.integer(nodata, 0, 4)
    e.integer(layout, 0, 3)
    e.integer(compress, 0, 2)
    e.integer(crs, 0, 2)
    e.integer(dx, -300, 300)
    e.integer(dy, -300, 300)
    e.integer(PIXEL_M.index(pixel_m), 0, 5, 8)
    e.boolean(False)  # rotated
    e.boolean(False)  # south up
    e.integer(7, 0, 7)  # no damage
    e.integer(0, 0, 2**32 - 1)
    e.integer(0, 0, 255, 1)
    e.boolean(raw)
    return e.data(values)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ramp = [100 + (i % 48) for i in range(48 * 48)]       # rises eastwards: ~11° at 5 m
    esa = [10, 20, 30, 40, 50, 60, 80, 90, 95, 100, 7]     # with an unmapped code
    seeds = {
        "dem_one_band": raster(True, 1, "Float32", ["grey"], ramp),
        "dem_alpha": raster(True, 2, "Float32", ["grey", "alpha"], [200] * 7),  # flat
        "dem_int16_wgs84_tiled": raster(False, 1, "Int16", ["grey"], ramp, crs=1, layout=1,
                                        compress=1),
        "dem_colour_image": raster(True, 3, "Float32", ["red", "green", "blue"], ramp),
        "landcover_esa": raster(True, 1, "Byte", ["grey"], esa, nodata=1),
        "landcover_palette": raster(True, 1, "Byte", ["palette"], esa, colour_table=True),
        "landcover_alpha": raster(True, 2, "Byte", ["grey", "alpha"], esa + [0, 255]),
        "landcover_int16_planar": raster(False, 1, "Int16", ["undefined"], [251, 5, 0, 1, 2],
                                         layout=3, compress=2, raw=True),
        "landcover_colour_image": raster(True, 3, "Byte", ["red", "green", "blue"], esa),
        "landcover_rgba": raster(True, 4, "Byte", ["red", "green", "blue", "alpha"], esa),
    }
    for name, data in seeds.items():
        with open(os.path.join(here, "terrain_%s.bin" % name), "wb") as f:
            f.write(data)
    print("make_terrain_seeds: wrote %d seeds" % len(seeds))


if __name__ == "__main__":
    main()
