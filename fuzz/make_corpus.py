#!/usr/bin/env python3
"""Writes the fuzz seed corpus (corpus/<harness>/) from the real data in data/: the smallest
scanned rock (binary STL) in every mesh format, crops of the Wog terrain as ESRI ASCII and as
GeoTIFF, and the example scenes. Plain Python, no third-party modules. Rerun after changing
data/; the output is committed (small)."""
import os
import struct
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
out = os.path.join(here, "corpus")


def put(harness, name, data):
    d = os.path.join(out, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def read_binary_stl(path):
    b = open(path, "rb").read()
    n = struct.unpack_from("<I", b, 80)[0]
    return [struct.unpack_from("<9f", b, 84 + 50 * t + 12) for t in range(n)]


def ascii_stl(tris):
    s = ["solid seed"]
    for t in tris:
        s.append(" facet normal 0 0 0\n  outer loop")
        for k in range(3):
            s.append("   vertex %.7g %.7g %.7g" % t[3 * k:3 * k + 3])
        s.append("  endloop\n endfacet")
    return "\n".join(s + ["endsolid seed\n"])


def binary_stl(tris):
    b = bytearray(b"seed".ljust(80, b" ")) + struct.pack("<I", len(tris))
    for t in tris:
        b += struct.pack("<12fH", 0, 0, 0, *t, 0)
    return bytes(b)


def indexed(tris):
    verts, index, faces = [], {}, []
    for t in tris:
        f = []
        for k in range(3):
            v = t[3 * k:3 * k + 3]
            if v not in index:
                index[v] = len(verts)
                verts.append(v)
            f.append(index[v])
        faces.append(f)
    return verts, faces


def obj(tris):
    v, f = indexed(tris)
    return "".join("v %.7g %.7g %.7g\n" % p for p in v) + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in f)


def ply_ascii(tris):
    v, f = indexed(tris)
    h = "ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n" \
        "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(v), len(f))
    return h + "".join("%.7g %.7g %.7g\n" % p for p in v) + "".join("3 %d %d %d\n" % tuple(x) for x in f)


def ply_binary(tris):
    v, f = indexed(tris)
    h = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
         "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(v), len(f)))
    b = bytearray(h.encode())
    for p in v:
        b += struct.pack("<3f", *p)
    for x in f:
        b += struct.pack("<B3i", 3, *x)
    return bytes(b)


def cube():
    c = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    tris = []
    for a, b, cc, d in quads:
        for t in ((a, b, cc), (a, cc, d)):
            tris.append(tuple(x * 0.1 for i in t for x in c[i]))
    return tris


def read_asc(path):
    lines = open(path).read().split("\n")
    head = {}
    i = 0
    while lines[i].split()[0].lower() in ("ncols", "nrows", "xllcenter", "yllcenter", "xllcorner", "yllcorner",
                                          "cellsize", "nodata_value"):
        k, v = lines[i].split()
        head[k.lower()] = float(v)
        i += 1
    rows = [[float(x) for x in l.split()] for l in lines[i:] if l.strip()]
    return head, rows


def asc(head, rows, corner=False):
    n = len(rows)
    s = "ncols %d\nnrows %d\n" % (len(rows[0]), n)
    if corner:
        s += "xllcorner %.10g\nyllcorner %.10g\n" % (head["xllcenter"] - 0.5 * head["cellsize"],
                                                   head["yllcenter"] - 0.5 * head["cellsize"])
    else:
        s += "xllcenter %.10g\nyllcenter %.10g\n" % (head["xllcenter"], head["yllcenter"])
    s += "cellsize %.10g\nNODATA_value -9999\n" % head["cellsize"]
    return s + "".join(" ".join("%.6g" % v for v in r) + "\n" for r in rows)


def geotiff(head, rows, fmt="f"):
    """Minimal strip GeoTIFF: one band, float32 ('f') or int16 ('h'), pixel scale + tiepoint,
    GDAL_NODATA."""
    h, w = len(rows), len(rows[0])
    bps = 32 if fmt == "f" else 16
    sf = 3 if fmt == "f" else 2
    pix = b"".join(struct.pack("<" + fmt, v if fmt == "f" else int(round(v))) for r in rows for v in r)
    cell = head["cellsize"]
    top = head["yllcenter"] + (h - 0.5) * cell
    left = head["xllcenter"] - 0.5 * cell
    scale = struct.pack("<3d", cell, cell, 0)
    tie = struct.pack("<6d", 0, 0, 0, left, top, 0)
    geokeys = struct.pack("<16H", 1, 1, 0, 3, 1024, 0, 1, 1, 1025, 0, 1, 1, 3076, 0, 1, 9001)
    nodata = b"-9999\0"
    entries = []  # (tag, type, count, payload bytes)
    extra = [(33550, 12, 3, scale), (33922, 12, 6, tie), (34735, 3, 16, geokeys), (42113, 2, len(nodata), nodata)]
    base = [(256, 3, 1, struct.pack("<H", w)), (257, 3, 1, struct.pack("<H", h)), (258, 3, 1, struct.pack("<H", bps)),
            (259, 3, 1, struct.pack("<H", 1)), (262, 3, 1, struct.pack("<H", 1)), (273, 4, 1, None),
            (277, 3, 1, struct.pack("<H", 1)), (278, 3, 1, struct.pack("<H", h)), (279, 4, 1, struct.pack("<I", len(pix))),
            (339, 3, 1, struct.pack("<H", sf))]
    entries = sorted(base + extra, key=lambda e: e[0])
    ifd_off = 8
    ifd_size = 2 + 12 * len(entries) + 4
    data_off = ifd_off + ifd_size
    blobs = bytearray()
    ifd = bytearray(struct.pack("<H", len(entries)))
    pix_off = None
    for tag, typ, count, payload in entries:
        if payload is None:
            payload = b"\0\0\0\0"
            pix_slot = len(ifd) + 8
        if len(payload) <= 4:
            ifd += struct.pack("<HHI", tag, typ, count) + payload.ljust(4, b"\0")
        else:
            ifd += struct.pack("<HHII", tag, typ, count, data_off + len(blobs))
            blobs += payload
            if len(blobs) % 2:
                blobs += b"\0"
    ifd += struct.pack("<I", 0)
    pix_off = data_off + len(blobs)
    struct.pack_into("<I", ifd, pix_slot, pix_off)
    return b"II*\0" + struct.pack("<I", ifd_off) + bytes(ifd) + bytes(blobs) + pix


def main():
    rock = read_binary_stl(os.path.join(root, "data/rocks/ibois_remeshed_high_res_A0.stl"))
    small = cube()
    for harness in ("stl", "mesh_stl"):
        put(harness, "rock_A0_binary.stl", binary_stl(rock))
        put(harness, "cube_binary.stl", binary_stl(small))
        put(harness, "cube_ascii.stl", ascii_stl(small))
    put("obj", "rock_A0.obj", obj(rock))
    put("obj", "cube.obj", obj(small))
    put("ply", "rock_A0_binary.ply", ply_binary(rock))
    put("ply", "cube_ascii.ply", ply_ascii(small))
    put("ply", "cube_binary.ply", ply_binary(small))

    head, rows = read_asc(os.path.join(root, "data/terrain/avaWog_crop64.asc"))
    n = len(rows)
    crops = {"wog_sw8": [r[:8] for r in rows[n - 8:]], "wog_nw8_nodata": [r[:8] for r in rows[:8]],
             "wog_16": [r[24:40] for r in rows[24:40]]}
    for name, c in crops.items():
        h = dict(head)
        put("asc", name + ".asc", asc(h, c))
        put("geotiff", name + "_f32.tif", geotiff(h, c, "f"))
    put("asc", "wog_sw8_corner.asc", asc(head, crops["wog_sw8"], corner=True))
    put("geotiff", "wog_sw8_i16.tif", geotiff(head, crops["wog_sw8"], "h"))

    for sub in ("examples/slope_stability", "examples/terrain_landslide"):
        for f in sorted(os.listdir(os.path.join(root, sub))):
            if f.endswith(".toml"):
                put("scene", f, open(os.path.join(root, sub, f)).read())
    put("scene", "sets.toml", "[time]\nend = 0.5\n[material]\ndensity = 2000\n%%\ntime.frames=3\n"
        "material.softening=regularised\nrocks.contents=[0.0, 0.1]\nstudy.set=[\"a=1\"]\nlayer=[{name=\"b\"}]\n")
    put("scene", "layers.toml", "[[layer]]\nname = \"top\"\ntop = [[0, 1], [1, 2.5e0]]\n[[layer]]\nname = \"b\"\n"
        "top = [[0, 0], [3, 0]]\n[output]\nvtk = false\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
