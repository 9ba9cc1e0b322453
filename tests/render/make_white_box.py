#!/usr/bin/env python3
"""A white box for the clipping test: a unit cube (flat normals, 24 vertices), base colour 1 and glTF's default
roughness, and no light and no camera, so fcomb lights it with its default key light (intensity pi) and frames it itself. Lit this way
diffuse plus specular exceed 1 (issue 13: "a white or light box under the default light renders saturated").

Usage: make_white_box.py OUT.gltf   (the buffer is embedded as a data URI; standard library only)
"""

import base64
import json
import struct
import sys

FACES = (  # normal, two tangent axes whose cross product is the normal (counter-clockwise seen from outside)
    ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (0, 0, 1), (1, 0, 0)),
    ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    ((0, 0, -1), (0, 1, 0), (1, 0, 0)),
)


def box():
    positions, normals, indices = [], [], []
    for n, u, v in FACES:
        base = len(positions)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            positions.append([0.5 * (n[i] + su * u[i] + sv * v[i]) for i in range(3)])
            normals.append(list(n))
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, normals, indices


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: make_white_box.py OUT.gltf", file=sys.stderr)
        return 2
    positions, normals, indices = box()
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    nor = b"".join(struct.pack("<3f", *p) for p in normals)
    idx = b"".join(struct.pack("<I", i) for i in indices)
    data = pos + nor + idx
    doc = {
        "asset": {"version": "2.0", "generator": "fcomb tests/render/make_white_box.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "white_box"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        # Only the base colour: roughness is glTF's default 1, which fcomb maps to n = 1 (the broadest lobe).
        "materials": [{"name": "white", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1]}}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos), "byteLength": len(nor), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos) + len(nor), "byteLength": len(idx), "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]},
            {"bufferView": 1, "componentType": 5126, "count": len(normals), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": len(indices), "type": "SCALAR"},
        ],
    }
    with open(sys.argv[1], "w") as f:
        json.dump(doc, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
