#!/usr/bin/env python3
"""A toy robot built from primitives: assets/robot.gltf + robot.bin, the stand-in for the paper's "Robot" (Fig. 8).

Boxes (flat-shaded: torso, head, pelvis, feet, hands, chest panel, mouth), cylinders (smooth sides, flat caps: limbs,
neck, antenna) and spheres (joints, eyes, antenna tip) give flat faces, long cylindrical streaks and round highlights
of several sizes. Every part is its own node and mesh under a root node "robot"; parts are modelled about their own
centre and placed by translation only. Y is up, the feet stand on y = 0 and the robot faces +Z.

Usage: make_robot.py [--out assets/robot.gltf]
"""

from __future__ import annotations

import math

import numpy as np

import gltf_writer as gw
from make_sphere import uv_sphere

PROG = "make_robot"

# role -> (shininess n, base colour); the n span the paper's range so highlights differ in size.
MATERIALS = {
    "rubber": (5, (0.10, 0.10, 0.12)),
    "paint": (36, (0.88, 0.52, 0.10)),
    "steel": (80, (0.55, 0.60, 0.66)),
    "lens": (128, (0.90, 0.12, 0.10)),
    "chrome": (256, (0.20, 0.36, 0.80)),
}

# name, shape, size, centre, material. Box size = (w, h, d); cylinder (radius, height) along Y; sphere (radius,).
PARTS = []
for side, sx in (("l", 1.0), ("r", -1.0)):  # the robot's left is +x (it faces +Z)
    PARTS += [
        (f"foot_{side}", "box", (0.26, 0.12, 0.40), (0.20 * sx, 0.06, 0.05), "rubber"),
        (f"shin_{side}", "cylinder", (0.09, 0.46), (0.20 * sx, 0.35, 0.0), "steel"),
        (f"knee_{side}", "sphere", (0.13,), (0.20 * sx, 0.64, 0.0), "chrome"),
        (f"thigh_{side}", "cylinder", (0.10, 0.42), (0.20 * sx, 0.91, 0.0), "steel"),
        (f"shoulder_{side}", "sphere", (0.14,), (0.56 * sx, 2.08, 0.0), "chrome"),
        (f"upper_arm_{side}", "cylinder", (0.08, 0.36), (0.60 * sx, 1.82, 0.0), "steel"),
        (f"elbow_{side}", "sphere", (0.11,), (0.60 * sx, 1.58, 0.0), "chrome"),
        (f"forearm_{side}", "cylinder", (0.07, 0.34), (0.60 * sx, 1.33, 0.0), "steel"),
        (f"hand_{side}", "box", (0.14, 0.18, 0.16), (0.60 * sx, 1.08, 0.0), "rubber"),
        (f"eye_{side}", "sphere", (0.065,), (0.13 * sx, 2.60, 0.23), "lens"),
    ]
PARTS += [
    ("pelvis", "box", (0.66, 0.20, 0.40), (0.0, 1.20, 0.0), "paint"),
    ("torso", "box", (0.90, 0.90, 0.50), (0.0, 1.75, 0.0), "paint"),
    ("chest_panel", "box", (0.46, 0.30, 0.04), (0.0, 1.85, 0.27), "steel"),
    ("neck", "cylinder", (0.09, 0.14), (0.0, 2.27, 0.0), "steel"),
    ("head", "box", (0.56, 0.42, 0.46), (0.0, 2.55, 0.0), "paint"),
    ("mouth", "box", (0.28, 0.05, 0.04), (0.0, 2.44, 0.24), "rubber"),
    ("antenna", "cylinder", (0.02, 0.24), (0.0, 2.88, 0.0), "steel"),
    ("antenna_tip", "sphere", (0.05,), (0.0, 3.03, 0.0), "lens"),
]

# Each face: outward normal, then in-plane axes (u, v) with u x v = normal, so corners -u-v, +u-v, +u+v, -u+v
# run counter-clockwise seen from outside.
_FACES = (((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
          ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
          ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0)))


def box(w: float, h: float, d: float):
    """Axis-aligned box about the origin, 4 vertices per face so each face is flat-shaded."""
    half = np.array([w, h, d]) * 0.5
    pos, nrm, tris = [], [], []
    for n, u, v in _FACES:
        n, u, v = (np.array(a, dtype=np.float64) for a in (n, u, v))
        base = len(pos)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append((n + su * u + sv * v) * half)
            nrm.append(n)
        tris += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return np.array(pos), np.array(nrm), np.array(tris, dtype=np.int64)


def cylinder(radius: float, height: float, segments: int = 32):
    """Cylinder along Y about the origin: smooth side (its own ring vertices) and flat caps (their own)."""
    ring = [(math.sin(2.0 * math.pi * j / segments), math.cos(2.0 * math.pi * j / segments)) for j in range(segments)]
    y0, y1 = -0.5 * height, 0.5 * height
    pos, nrm, tris = [], [], []
    for s, c in ring:  # side: bottom and top vertex per angle, normal radial
        pos += [(radius * s, y0, radius * c), (radius * s, y1, radius * c)]
        nrm += [(s, 0.0, c), (s, 0.0, c)]
    for j in range(segments):
        b0, t0, b1, t1 = 2 * j, 2 * j + 1, 2 * ((j + 1) % segments), 2 * ((j + 1) % segments) + 1
        tris += [(b0, b1, t1), (b0, t1, t0)]
    for y, ny in ((y1, 1.0), (y0, -1.0)):  # caps: centre plus ring, normal +-Y
        centre = len(pos)
        pos.append((0.0, y, 0.0))
        nrm.append((0.0, ny, 0.0))
        for s, c in ring:
            pos.append((radius * s, y, radius * c))
            nrm.append((0.0, ny, 0.0))
        for j in range(segments):
            a, b = centre + 1 + j, centre + 1 + (j + 1) % segments
            tris.append((centre, a, b) if ny > 0 else (centre, b, a))
    return np.array(pos), np.array(nrm), np.array(tris, dtype=np.int64)


def shape(kind: str, size):
    if kind == "box":
        return box(*size)
    if kind == "cylinder":
        return cylinder(*size)
    return uv_sphere(size[0], 32, 16) if size[0] > 0.08 else uv_sphere(size[0], 24, 12)


def main() -> None:
    ap = gw.OneLineParser(prog=PROG, description="Build the primitive robot scene.")
    ap.add_argument("--out", default=gw.asset_path("robot.gltf"), help="output .gltf (the .bin goes beside it)")
    args = ap.parse_args()

    b = gw.GltfBuilder("make_robot.py")
    mats = {role: b.material(role, n, color) for role, (n, color) in MATERIALS.items()}
    geoms: dict = {}  # left/right twins share accessors; each part still gets its own mesh and node
    children, nv, nt = [], 0, 0
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for name, kind, size, centre, role in PARTS:
        if (kind, size) not in geoms:
            pos, nrm, tri = shape(kind, size)
            geoms[(kind, size)] = (b.geometry(pos, nrm, tri), pos)
            nv, nt = nv + len(pos), nt + len(tri)
        geom, pos = geoms[(kind, size)]
        lo, hi = np.minimum(lo, pos.min(axis=0) + centre), np.maximum(hi, pos.max(axis=0) + centre)
        children.append(b.node(name, mesh=b.mesh(name, [(geom, mats[role])]), translation=centre))
    robot = b.node("robot", children=children)
    eye, target = gw.frame_box(lo.tolist(), hi.tolist(), (0.35, 0.25, 1.0), 0.6)
    camera = b.camera("camera", eye, target, 0.6)
    light = b.directional_light("key_light", (0.4, -0.7, -0.6), 3.0)  # from upper left, in front
    b.scene("robot", [robot, camera, light])
    b.write(args.out)
    print(f"{PROG}: wrote {args.out}: {len(PARTS)} parts, {nv} vertices, {nt} triangles (stored; twins share), "
          f"{len(MATERIALS)} materials")


if __name__ == "__main__":
    gw.run(PROG, main)
