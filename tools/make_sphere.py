#!/usr/bin/env python3
"""UV-sphere test scenes: assets/sphere.gltf and assets/spheres.gltf (each with its .bin).

sphere.gltf: one unit sphere at the origin, one material, and deliberately no camera and no light, so the renderer
has to fall back on its defaults. spheres.gltf: four spheres of radius 0.5 in a row along x, shininess
n = 5, 36, 80, 256 from left to right, with a key light and a camera. `uv_sphere` is also used by make_robot.py.

Usage: make_sphere.py [--out assets/sphere.gltf] [--out-row assets/spheres.gltf]
"""

from __future__ import annotations

import math

import numpy as np

import gltf_writer as gw

PROG = "make_sphere"
ROW = ((5, (0.80, 0.22, 0.18)), (36, (0.90, 0.62, 0.15)), (80, (0.25, 0.65, 0.30)), (256, (0.22, 0.40, 0.85)))


def uv_sphere(radius: float, segments: int = 64, rings: int = 32):
    """Sphere about the origin, poles on +-Y, one vertex per pole (no texture seam needed), smooth normals.

    Returns float64 positions, unit normals and counter-clockwise (outward-facing) triangles.
    Trigonometry comes from `math` (the platform libm), not numpy's vectorised kernels, which vary with the CPU.
    """
    dirs = [(0.0, 1.0, 0.0)]
    for k in range(1, rings):
        phi = math.pi * k / rings
        sp, cp = math.sin(phi), math.cos(phi)
        for j in range(segments):
            th = 2.0 * math.pi * j / segments
            dirs.append((sp * math.sin(th), cp, sp * math.cos(th)))
    dirs.append((0.0, -1.0, 0.0))
    n = np.array(dirs)
    n /= np.sqrt((n * n).sum(axis=1))[:, None]
    last = len(dirs) - 1

    def ring(k, j):  # vertex id of ring k (1..rings-1), longitude j (wraps)
        return 1 + (k - 1) * segments + j % segments

    tris = []
    for j in range(segments):
        tris.append((0, ring(1, j), ring(1, j + 1)))
        for k in range(1, rings - 1):
            a, b, c, d = ring(k, j), ring(k + 1, j), ring(k + 1, j + 1), ring(k, j + 1)
            tris += [(a, b, c), (a, c, d)]
        tris.append((ring(rings - 1, j), last, ring(rings - 1, j + 1)))
    return n * radius, n, np.array(tris, dtype=np.int64)


def write_single(path: str) -> tuple[int, int, int]:
    b = gw.GltfBuilder("make_sphere.py")
    pos, nrm, tri = uv_sphere(1.0)
    mesh = b.mesh("sphere", [(b.geometry(pos, nrm, tri), b.material("gloss", 80, (0.8, 0.8, 0.8)))])
    b.scene("sphere", [b.node("sphere", mesh=mesh)])
    b.write(path)
    return len(pos), len(tri), 1


def write_row(path: str) -> tuple[int, int, int]:
    b = gw.GltfBuilder("make_sphere.py")
    radius, spacing = 0.5, 1.25
    pos, nrm, tri = uv_sphere(radius)
    geom = b.geometry(pos, nrm, tri)  # one set of accessors shared by the four meshes
    nodes = []
    for k, (n, color) in enumerate(ROW):
        mesh = b.mesh(f"sphere_n{n}", [(geom, b.material("gloss", n, color))])
        x = (k - (len(ROW) - 1) / 2.0) * spacing
        nodes.append(b.node(f"sphere_n{n}", mesh=mesh, translation=(x, 0.0, 0.0)))
    half = (len(ROW) - 1) / 2.0 * spacing + radius
    eye, target = gw.frame_box((-half, -radius, -radius), (half, radius, radius), (0.0, 0.25, 1.0), 0.6)
    nodes.append(b.camera("camera", eye, target, 0.6))
    nodes.append(b.directional_light("key_light", (0.4, -0.7, -0.6), 3.0))
    b.scene("spheres", nodes)
    b.write(path)
    return len(pos), len(tri), len(ROW)  # stored once, drawn four times


def main() -> None:
    ap = gw.OneLineParser(prog=PROG, description="Write the sphere test scenes.")
    ap.add_argument("--out", default=gw.asset_path("sphere.gltf"), help="single sphere .gltf (.bin beside it)")
    ap.add_argument("--out-row", default=gw.asset_path("spheres.gltf"), help="row of four spheres .gltf")
    args = ap.parse_args()
    if args.out == args.out_row:
        raise ValueError("--out and --out-row must differ")
    done = []
    for path, write in ((args.out, write_single), (args.out_row, write_row)):
        v, t, m = write(path)
        done.append(f"{path} ({v} vertices, {t} triangles, {m} material{'s' if m > 1 else ''})")
    print(f"{PROG}: wrote " + "; ".join(done) + " [spheres: one mesh drawn four times]")


if __name__ == "__main__":
    gw.run(PROG, main)
