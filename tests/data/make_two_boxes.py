#!/usr/bin/env python3
# @brief Writes the hand-made glTF fixtures: two_boxes.glb (two transformed boxes) and bad_index.glb.
#
# Built with nothing but struct/json so it shares no code with wifixr's own writer. Expected
# values (for tests/assets/gltf_test.cpp), in ENU metres after gltf (x, y, z) -> enu (x, -z, y):
#   node 0: unit cube, scale (2, 2, 4), 90 deg about +y, then translate (10, 1, 0)
#           -> x [8, 12], y [-1, 1], z [0, 2]; red material, 16-bit indices
#   node 1: translate (0, 0, -20) with child node 2: matrix = translate(0, 2.5, 0) * scale(4, 5, 6)
#           -> x [-2, 2], y [17, 23], z [0, 5]; green COLOR_0, 32-bit indices
#   total: 48 vertices, 72 indices, bounds x [-2, 12], y [-1, 23], z [0, 5]
# Run: python3 tests/data/make_two_boxes.py (from the repository root).
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def cube():
    """24 vertices (4 per face, outward normals) and 36 counter-clockwise indices."""
    pos, nrm, idx = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            u = [0.0, 0.0, 0.0]
            v = [0.0, 0.0, 0.0]
            u[(axis + 1) % 3] = 0.5
            v[(axis + 2) % 3] = 0.5 * sign  # flips winding with the face's sign
            c = [0.5 * x for x in n]
            base = len(pos)
            for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                pos.append([c[k] + su * u[k] + sv * v[k] for k in range(3)])
                nrm.append(n)
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, idx


def check_winding(pos, nrm, idx):
    for t in range(0, len(idx), 3):
        a, b, c = (pos[i] for i in idx[t:t + 3])
        e1 = [b[k] - a[k] for k in range(3)]
        e2 = [c[k] - a[k] for k in range(3)]
        cr = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
        assert sum(cr[k] * nrm[idx[t]][k] for k in range(3)) > 0


def build(bad_index=False):
    pos, nrm, idx = cube()
    check_winding(pos, nrm, idx)
    idx16 = list(idx)
    if bad_index:
        idx16[7] = 99
    bin_ = bytearray()

    def add(data):
        while len(bin_) % 4:
            bin_.append(0)
        off = len(bin_)
        bin_.extend(data)
        return off, len(data)

    views = []
    for data in (b"".join(struct.pack("<3f", *p) for p in pos),
                 b"".join(struct.pack("<3f", *n) for n in nrm),
                 b"".join(struct.pack("<3f", 0.1, 0.7, 0.2) for _ in pos),
                 struct.pack("<%dH" % len(idx16), *idx16),
                 struct.pack("<%dI" % len(idx), *idx)):
        off, length = add(data)
        views.append({"buffer": 0, "byteOffset": off, "byteLength": length})
    while len(bin_) % 4:
        bin_.append(0)

    s = math.sqrt(0.5)
    translate_scale = [4, 0, 0, 0, 0, 5, 0, 0, 0, 0, 6, 0, 0, 2.5, 0, 1]  # column-major
    doc = {
        "asset": {"version": "2.0", "generator": "tests/data/make_two_boxes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [
            {"mesh": 0, "translation": [10, 1, 0], "rotation": [0, s, 0, s], "scale": [2, 2, 4]},
            {"translation": [0, 0, -20], "children": [2]},
            {"mesh": 1, "matrix": translate_scale},
        ],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1.0]}}],
        "meshes": [
            {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 3, "material": 0}]},
            {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "COLOR_0": 2}, "indices": 4, "mode": 4}]},
        ],
        "buffers": [{"byteLength": len(bin_)}],
        "bufferViews": views,
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 24, "type": "VEC3",
             "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]},
            {"bufferView": 1, "componentType": 5126, "count": 24, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 24, "type": "VEC3"},
            {"bufferView": 3, "componentType": 5123, "count": 36, "type": "SCALAR"},
            {"bufferView": 4, "componentType": 5125, "count": 36, "type": "SCALAR"},
        ],
    }
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    total = 12 + 8 + len(js) + 8 + len(bin_)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js +
            struct.pack("<I4s", len(bin_), b"BIN\0") + bytes(bin_))


if __name__ == "__main__":
    for name, bad in (("two_boxes.glb", False), ("bad_index.glb", True)):
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(build(bad))
        print("wrote", os.path.join(HERE, name))
