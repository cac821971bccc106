"""The independent reader of x3d-pack's round-trip tests: laspy (with lazrs
for LAZ) writes the test's LAS/LAZ files and reads every file back.

    python3 laspy-oracle.py write <folder>       writes the generated files
    python3 laspy-oracle.py dump <file> <out>    <out>.json + <out>.bin: every point's values
    python3 laspy-oracle.py copc <file> <out>    a COPC copy of a LAS 1.4 file, written by copclib

laspy reads only the first Extra Bytes VLR (it calls the bytes of the others
"ExtraBytes"), so the Extra Bytes fields of every EB VLR are typed here from
the descriptors laspy parsed, over the raw records laspy decoded.
"""
import json
import struct
import sys

import numpy as np
import laspy

RNG = np.random.default_rng(8)
N = 3000

# laspy dimension names -> x3d-pack attribute names
NAMES = {
    "intensity": "intensity",
    "classification": "classification",
    "return_number": "returnNumber",
    "number_of_returns": "numberOfReturns",
    "scan_angle_rank": "scanAngleRank",
    "scan_angle": "scanAngle",
    "user_data": "userData",
    "point_source_id": "pointSourceId",
    "gps_time": "gpsTime",
    "nir": "nir",
}

EB_DTYPES = [None, "u1", "i1", "u2", "i2", "u4", "i4", "u8", "i8", "f4", "f8"]


def make(version, point_format, colors=None, extra=None):
    header = laspy.LasHeader(point_format=point_format, version=version)
    header.scales = np.array([0.001, 0.001, 0.001])
    header.offsets = np.array([500000.0, 4200000.0, 0.0])
    if extra:
        header.add_extra_dims(extra)
    las = laspy.LasData(header)
    las.x = 500000 + RNG.uniform(0, 200, N)
    las.y = 4200000 + RNG.uniform(0, 150, N)
    las.z = RNG.uniform(0, 40, N)
    las.intensity = RNG.integers(0, 65536, N)
    las.return_number = RNG.integers(1, 6 if point_format < 6 else 16, N)
    las.number_of_returns = RNG.integers(1, 6 if point_format < 6 else 16, N)
    las.classification = RNG.integers(0, 32 if point_format < 6 else 256, N)
    las.user_data = RNG.integers(0, 256, N)
    las.point_source_id = RNG.integers(0, 65536, N)
    if point_format < 6:
        las.scan_angle_rank = RNG.integers(-90, 91, N)
    else:
        las.scan_angle = RNG.integers(-15000, 15001, N)
    if "gps_time" in las.point_format.dimension_names:
        las.gps_time = 1e8 + np.arange(N) * 0.25
    if colors:
        scale = {"byte": (0, 256, 1), "high": (0, 256, 256), "scale": (0, 65536, 1)}[colors]
        for c in ("red", "green", "blue"):
            setattr(las, c, RNG.integers(scale[0], scale[1], N) * scale[2])
    if "nir" in las.point_format.dimension_names:
        las.nir = RNG.integers(0, 65536, N)
    for params in extra or []:
        values = RNG.integers(0, 1000, N) if params.type != np.float32 else RNG.uniform(-5, 5, N)
        setattr(las, params.name, values if params.scales is None else values * 0.01)
    return las


def split_extra_bytes_vlr(path):
    """Rewrites an uncompressed LAS 1.4 file so that its one Extra Bytes VLR of k descriptors becomes k VLRs."""
    data = bytearray(open(path, "rb").read())
    header_size = struct.unpack_from("<H", data, 94)[0]
    point_offset, vlr_count = struct.unpack_from("<II", data, 96)
    at = header_size
    vlrs = []
    for _ in range(vlr_count):
        length = struct.unpack_from("<H", data, at + 20)[0]
        vlrs.append(bytes(data[at : at + 54 + length]))
        at += 54 + length
    out = []
    for v in vlrs:
        user = v[2:18].rstrip(b"\0")
        record = struct.unpack_from("<H", v, 18)[0]
        if user == b"LASF_Spec" and record == 4:
            for d in range(54, len(v), 192):
                head = bytearray(v[:54])
                struct.pack_into("<H", head, 20, 192)
                out.append(bytes(head) + v[d : d + 192])
        else:
            out.append(v)
    vlr_bytes = b"".join(out)
    grown = len(vlr_bytes) - (point_offset - header_size)
    head = bytearray(data[:header_size])
    struct.pack_into("<II", head, 96, point_offset + grown, len(out))
    evlr = struct.unpack_from("<Q", head, 235)[0]
    if evlr:
        struct.pack_into("<Q", head, 235, evlr + grown)
    open(path, "wb").write(bytes(head) + vlr_bytes + bytes(data[point_offset:]))


def write(folder):
    files = {
        "f0-las12.las": make("1.2", 0),
        "f1-las13.las": make("1.3", 1),
        "f2-las12-8bit-colors.las": make("1.2", 2, colors="byte"),
        "f3-las12-16bit-colors.laz": make("1.2", 3, colors="scale"),
        "f6-las14.las": make("1.4", 6),
        "f7-las14-high-byte-colors.laz": make("1.4", 7, colors="high"),
        "f8-las14.las": make("1.4", 8, colors="scale"),
    }
    for name, las in files.items():
        las.write(f"{folder}/{name}")
    two = make(
        "1.4",
        8,
        colors="scale",
        extra=[
            laspy.ExtraBytesParams(name="Deviation", type=np.uint16, description="pulse deviation"),
            laspy.ExtraBytesParams(name="reflectance", type=np.int32, scales=np.array([0.01]), offsets=np.array([0.0])),
            laspy.ExtraBytesParams(name="amplitude", type=np.float32),
        ],
    )
    two.write(f"{folder}/f8-las14-three-eb-vlrs.las")
    split_extra_bytes_vlr(f"{folder}/f8-las14-three-eb-vlrs.las")
    print(json.dumps(sorted(list(files) + ["f8-las14-three-eb-vlrs.las"])))


def write_copc(path, out):
    """A COPC file (copclib) of a root node holding every 10th point and up to 8 children."""
    import copclib as copc

    src = laspy.read(path)
    las = laspy.convert(src, point_format_id=7) if src.point_format.id not in (6, 7, 8) else src
    h = las.header
    cfg = copc.CopcConfigWriter(7, copc.Vector3(*h.scales), copc.Vector3(*h.offsets))
    lh = cfg.las_header
    mins, maxs = h.mins, h.maxs
    lh.min = copc.Vector3(*mins)
    lh.max = copc.Vector3(*maxs)
    center = (mins + maxs) / 2
    half = float(max(maxs - mins)) / 2 * 1.001
    info = cfg.copc_info
    info.center_x, info.center_y, info.center_z = map(float, center)
    info.halfsize = half
    info.spacing = half * 2 / 128
    writer = copc.FileWriter(out, cfg)
    n = len(las.x)
    x, y, z = np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)
    F = {d: np.asarray(las[d]) for d in ['intensity','return_number','number_of_returns','classification','point_source_id','gps_time','red','green','blue','user_data','scan_angle']}
    octant = ((x >= center[0]).astype(int) * 1, (y >= center[1]).astype(int), (z >= center[2]).astype(int))
    root = np.arange(n) % 10 == 0
    groups = {(0, 0, 0, 0): np.nonzero(root)[0]}
    for i in range(8):
        dx, dy, dz = (i >> 2) & 1, (i >> 1) & 1, i & 1
        sel = np.nonzero(~root & (octant[0] == dx) & (octant[1] == dy) & (octant[2] == dz))[0]
        if len(sel):
            groups[(1, dx, dy, dz)] = sel
    wh = writer.copc_config.las_header
    for key, idx in groups.items():
        pts = copc.Points(wh)
        for j in idx:
            p = pts.CreatePoint()
            p.x, p.y, p.z = float(x[j]), float(y[j]), float(z[j])
            p.intensity = int(F['intensity'][j])
            p.return_number = int(F['return_number'][j])
            p.number_of_returns = int(F['number_of_returns'][j])
            p.classification = int(F['classification'][j])
            p.point_source_id = int(F['point_source_id'][j])
            p.gps_time = float(F['gps_time'][j])
            p.red, p.green, p.blue = int(F['red'][j]), int(F['green'][j]), int(F['blue'][j])
            p.user_data = int(F['user_data'][j])
            pts.AddPoint(p)
        writer.AddNode(copc.VoxelKey(*key), pts)
    writer.Close()


def extra_bytes(las):
    """Every Extra Bytes field of every EB VLR, typed over the raw records."""
    structs = []
    for vlr in list(las.header.vlrs) + list(las.header.evlrs or []):
        if isinstance(vlr, laspy.vlrs.known.ExtraBytesVlr):
            structs.extend(vlr.extra_bytes_structs)
    fmt = las.point_format
    size = fmt.size
    standard = size - fmt.num_extra_bytes
    raw = las.points.array.view(np.uint8).reshape(-1, size)[:, standard:]
    out = {}
    at = 0
    for s in structs:
        name = s.name.decode() if isinstance(s.name, bytes) else s.name
        name = name.rstrip("\0")
        if s.data_type == 0:
            at += s.options
            continue
        components = (s.data_type - 1) // 10 + 1
        dtype = np.dtype(EB_DTYPES[(s.data_type - 1) % 10 + 1]).newbyteorder("<")
        width = dtype.itemsize * components
        values = np.ascontiguousarray(raw[:, at : at + width]).view(dtype).reshape(-1, components)
        at += width
        scaled = (s.options & 8) or (s.options & 16)
        if scaled:
            scale = np.array(s.scale[:components]) if s.options & 8 else 1.0
            offset = np.array(s.offset[:components]) if s.options & 16 else 0.0
            values = values * scale + offset
        out[name] = values.reshape(-1)
    return out


def dump(path, out):
    las = laspy.read(path)
    fields = {"x": np.asarray(las.x, dtype="<f8"), "y": np.asarray(las.y, dtype="<f8"), "z": np.asarray(las.z, dtype="<f8")}
    names = set(las.point_format.dimension_names)
    for dim, name in NAMES.items():
        if dim in names:
            fields[name] = np.asarray(las[dim])
    if "red" in names:
        fields["rgb"] = np.stack([np.asarray(las.red), np.asarray(las.green), np.asarray(las.blue)], axis=1).reshape(-1).astype("<u2")
    fields.update(extra_bytes(las))
    header = {"count": int(las.header.point_count), "version": str(las.header.version), "format": las.point_format.id, "fields": {}}
    offset = 0
    with open(out + ".bin", "wb") as f:
        for name, values in fields.items():
            values = np.ascontiguousarray(values)
            if values.dtype.kind == "f":
                values = values.astype("<f8")
            elif values.dtype.kind in "iu":
                values = values.astype(values.dtype.newbyteorder("<"))
            data = values.tobytes()
            pad = (-offset) % 8
            f.write(b"\0" * pad)
            offset += pad
            header["fields"][name] = {"dtype": values.dtype.str, "offset": offset, "length": int(values.size)}
            f.write(data)
            offset += len(data)
    with open(out + ".json", "w") as f:
        json.dump(header, f)


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(sys.argv[2])
    elif sys.argv[1] == "copc":
        write_copc(sys.argv[2], sys.argv[3])
    else:
        dump(sys.argv[2], sys.argv[3])
