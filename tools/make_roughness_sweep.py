#!/usr/bin/env python3
"""Roughness-sweep scene: a plane whose metallicRoughnessTexture sweeps n from 5 (left) to 10000 (right).

One 4 x 1 plane (subdivided 64 x 16, so per-vertex effects stay small) facing +Z, camera on +Z, a directional light
from the upper front so the highlight runs along the plane. The texture (256 x 8, in the .bin as a bufferView image)
holds glTF roughness in G: column u gives n = 5 * 2000^u (log-spaced), r = (2 / (n + 2))^(1/4), the inverse of the
renderer's mapping n = 2 / r^4 - 2 (host/shading/shininess_mapping.hpp), rounded to 8 bits. roughnessFactor 1; no
extras.fcomb.shininess, so the n per pixel comes from the texture (docs/rendering.md, section 4).

Usage: make_roughness_sweep.py [--out out/sweep/roughness_sweep.gltf]
"""

from __future__ import annotations

import argparse
import math
import struct
import sys
import zlib

import numpy as np

import gltf_writer as gw

PROG = "make_roughness_sweep"
TEX_W, TEX_H = 256, 8
N_MIN, N_MAX = 5.0, 10000.0


def roughness_for(u: float) -> float:
    n = N_MIN * (N_MAX / N_MIN) ** u
    return (2.0 / (n + 2.0)) ** 0.25


def png_rgba(width: int, height: int, rows: list[bytes]) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    raw = b"".join(b"\0" + r for r in rows)
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def build(path: str) -> tuple[int, int]:
    b = gw.GltfBuilder("make_roughness_sweep.py")
    for kind in ("images", "samplers", "textures"):
        b.lists[kind] = []
    nx, ny = 64, 16
    pos, nrm, uv, tri = [], [], [], []
    for j in range(ny + 1):
        for i in range(nx + 1):
            u, v = i / nx, j / ny
            pos.append((-2.0 + 4.0 * u, 0.5 - v, 0.0))
            nrm.append((0.0, 0.0, 1.0))
            uv.append((u, v))
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            tri += [(a, a + nx + 1, a + 1), (a + 1, a + nx + 1, a + nx + 2)]
    geo = b.geometry(np.array(pos), np.array(nrm), np.array(tri))
    uvs = np.ascontiguousarray(uv, dtype="<f4")
    geo["attributes"]["TEXCOORD_0"] = b._add("accessors", {
        "bufferView": b._view(uvs.tobytes(), gw.ARRAY_BUFFER), "componentType": gw.FLOAT,
        "count": len(uv), "type": "VEC2"})
    row = bytearray()
    for x in range(TEX_W):
        g = int(round(255.0 * roughness_for((x + 0.5) / TEX_W)))
        row += bytes((0, g, 0, 255))
    png = png_rgba(TEX_W, TEX_H, [bytes(row)] * TEX_H)
    view = len(b.lists["bufferViews"])
    b.lists["bufferViews"].append({"buffer": 0, "byteOffset": len(b.blob), "byteLength": len(png)})
    b.blob += png
    b.blob += b"\0" * (-len(b.blob) % 4)
    b.lists["images"].append({"bufferView": view, "mimeType": "image/png", "name": "roughness_sweep"})
    b.lists["samplers"].append({"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071})
    b.lists["textures"].append({"source": 0, "sampler": 0})
    mat = b._add("materials", {"name": "sweep_n5_to_n10000", "pbrMetallicRoughness": {
        "baseColorFactor": [0.18, 0.18, 0.2, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0,
        "metallicRoughnessTexture": {"index": 0}}})
    mesh = b.mesh("sweep", [(geo, mat)])
    nodes = [b.node("sweep", mesh=mesh),
             b.camera("camera", (0.0, 0.0, 3.2), (0.0, 0.0, 0.0), yfov=0.7),
             b.directional_light("key", (0.0, -0.35, -1.0), intensity=math.pi)]
    b.scene("roughness_sweep", nodes)
    b.write(path)
    return len(pos), len(tri)


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("--out", default="out/sweep/roughness_sweep.gltf")
    try:
        a = p.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    try:
        verts, tris = build(a.out)
    except (OSError, ValueError) as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    print(f"{PROG}: {a.out}: {verts} vertices, {tris} triangles, n from {N_MIN:g} to {N_MAX:g} across the plane")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
