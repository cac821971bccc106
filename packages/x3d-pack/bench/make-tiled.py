"""Writes a large LAZ file by tiling the Autzen sample on a grid and jittering
each copy (a few centimetres, and its own colour shift), in chunks, with
laspy + lazrs: the input of x3d-pack's memory and throughput bench.

    python3 make-tiled.py autzen_trim.laz out.laz <points>
"""
import sys

import numpy as np
import laspy

source, out, target = sys.argv[1], sys.argv[2], int(sys.argv[3])
las = laspy.read(source)
n = len(las.points)
tiles = -(-target // n)
side = int(np.ceil(np.sqrt(tiles)))
extent = las.header.maxs - las.header.mins
header = laspy.LasHeader(point_format=las.point_format.id, version=las.header.version)
header.scales = las.header.scales
header.offsets = las.header.offsets
for vlr in las.header.vlrs:
    header.vlrs.append(vlr)
rng = np.random.default_rng(1)
written = 0
with laspy.open(out, mode="w", header=header, do_compress=True) as writer:
    for t in range(tiles):
        count = min(n, target - written)
        if count <= 0:
            break
        tile = laspy.ScaleAwarePointRecord.zeros(count, header=header)
        for name in las.point_format.dimension_names:
            tile[name] = las.points[name][:count]
        ix, iy = t % side, t // side
        tile.x = las.x[:count] + ix * extent[0] + rng.normal(0, 0.05, count)
        tile.y = las.y[:count] + iy * extent[1] + rng.normal(0, 0.05, count)
        tile.z = las.z[:count] + rng.normal(0, 0.05, count)
        writer.write_points(tile)
        written += count
print(written)
