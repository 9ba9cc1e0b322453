#!/usr/bin/env python3
"""Tessellate Newell's Utah teapot (tools/teapot_data.py) into assets/teapot.gltf + teapot.bin.

Each bicubic Bezier patch is sampled on an (N+1) x (N+1) grid; normals come from the analytic partial derivatives,
with the lid-top and bottom-centre poles resolved by the mixed partial. Seam vertices are welded only where both
position and normal agree, then triangles collapsed by the weld (at the poles) are dropped. The result is turned from
the data's Z-up into glTF's Y-up and scaled by 1/3: base on y = 0, height 1.05, handle to x = -1, spout towards +x.

Usage: make_teapot.py [--out assets/teapot.gltf] [--segments 16]
"""

from __future__ import annotations

import argparse
import os

import numpy as np

import gltf_writer as gw
import teapot_data as td

PROG = "make_teapot"
SCALE = 1.0 / 3.0
BODY_GROUPS = ("rim", "body", "handle", "spout", "bottom")
WELD_POS_TOL = 1e-7  # data units; seam samples agree to ~1e-15, distinct samples are >= 1e-3 apart
WELD_COS_TOL = 0.99985  # normals within ~1 degree count as the same; anything wider stays a crease


def bernstein(n: int):
    """Cubic Bernstein basis and its derivative at t = k/n, each (n+1, 4)."""
    t = np.array([k / n for k in range(n + 1)])
    s = np.array([(n - k) / n for k in range(n + 1)])  # 1 - t without the rounding of a subtraction
    b = np.stack([s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t], axis=1)
    db = np.stack([-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t], axis=1)
    return b, db


def _cross(a, b):
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
                     a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


def _norm(a):
    return np.sqrt((a * a).sum(axis=-1))


def eval_patch(ctrl, b, db):
    """Surface S, partials Su, Sv and the mixed partial Suv on the grid; index [a, c] = (v_a, u_c).

    Plain multiply-adds in a fixed order (no BLAS), so the output is bit-identical on every machine.
    """
    m = b.shape[0]
    out = [np.zeros((m, m, 3)) for _ in range(4)]
    for i in range(4):
        for j in range(4):
            p = ctrl[i, j]
            for k, (bv, bu) in enumerate(((b, b), (b, db), (db, b), (db, db))):
                out[k] += (bv[:, i][:, None] * bu[:, j][None, :])[..., None] * p
    return out


def patch_normals(su, sv, suv):
    """Unit normals Su x Sv. Where a partial vanishes (a pole, where a patch edge collapses to a point) it is
    replaced by the mixed partial, the limit of Su/dv (or Sv/du) towards that edge, signed so orientation is kept;
    anything still degenerate takes the normal of the next sample inwards."""
    m = su.shape[0]
    scale = np.maximum(_norm(su), _norm(sv))[..., None] + 1e-300
    edge_sign = np.zeros(m)
    edge_sign[0], edge_sign[-1] = 1.0, -1.0  # S_u ~ +dv*Suv next to v = 0, ~ -dv*Suv next to v = 1
    su_bad = _norm(su)[..., None] < 1e-9 * scale
    sv_bad = _norm(sv)[..., None] < 1e-9 * scale
    su = np.where(su_bad, edge_sign[:, None, None] * suv, su)
    sv = np.where(sv_bad, edge_sign[None, :, None] * suv, sv)
    n = _cross(su, sv)
    length = _norm(n)
    ok = length > 1e-12 * scale[..., 0] ** 2
    n = np.where(ok[..., None], n / np.where(ok, length, 1.0)[..., None], 0.0)
    for a, c in zip(*np.nonzero(~ok)):  # neighbour fallback: step towards the patch centre
        a2, c2 = a + (1 if a < m // 2 else -1), c + (1 if c < m // 2 else -1)
        for aa, cc in ((a2, c), (a, c2), (a2, c2)):
            if ok[aa, cc]:
                n[a, c] = n[aa, cc]
                break
        else:
            raise ValueError(f"no usable normal near sample ({a}, {c})")
    return n


def tessellate(patch_ids, segments: int):
    """Positions, normals (float64, Z-up data units) and triangles of the given patches, before welding."""
    pts = np.array(td.POINTS, dtype=np.float64)
    b, db = bernstein(segments)
    m = segments + 1
    grid = np.arange(m * m).reshape(m, m)
    quad = np.stack([grid[:-1, :-1], grid[:-1, 1:], grid[1:, 1:], grid[1:, :-1]], axis=-1).reshape(-1, 4)
    # Su x Sv is the outward normal for this data, and (v,u),(v,u+1),(v+1,u+1) winds counter-clockwise about it.
    local_tris = np.concatenate([quad[:, [0, 1, 2]], quad[:, [0, 2, 3]]])
    positions, normals, tris = [], [], []
    for k, p in enumerate(patch_ids):
        ctrl = pts[list(td.PATCHES[p])].reshape(4, 4, 3)
        s, su, sv, suv = eval_patch(ctrl, b, db)
        positions.append(s.reshape(-1, 3))
        normals.append(patch_normals(su, sv, suv).reshape(-1, 3))
        tris.append(local_tris + k * m * m)
    return np.concatenate(positions), np.concatenate(normals), np.concatenate(tris)


def weld(positions, normals, tris):
    """Merge vertices at the same place with the same normal (first one wins); drop collapsed triangles."""
    cell = 1e-5  # hash cell much larger than the tolerance, so probing the 27 cells around finds every match
    keys = [tuple(k) for k in np.floor(positions / cell).astype(np.int64).tolist()]
    buckets: dict[tuple, list[int]] = {}  # cell -> original ids of the vertices kept so far
    new_id: dict[int, int] = {}
    remap = np.empty(len(positions), dtype=np.int64)

    def find(v):
        kx, ky, kz = keys[v]
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for w in buckets.get((kx + dx, ky + dy, kz + dz), ()):
                        if (np.abs(positions[w] - positions[v]).max() <= WELD_POS_TOL
                                and normals[w] @ normals[v] >= WELD_COS_TOL):
                            return w
        return -1

    for v in range(len(positions)):
        w = find(v)
        if w < 0:
            w = v
            new_id[v] = len(new_id)
            buckets.setdefault(keys[v], []).append(v)
        remap[v] = new_id[w]
    kept = sorted(new_id, key=new_id.get)
    t = remap[tris]
    t = t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]
    return positions[kept], normals[kept], t


def to_gltf_frame(positions, normals):
    """Z-up data -> Y-up glTF: (x, y, z) -> (x, z, -y), a proper rotation, so winding is kept; then scale."""
    rot = lambda a: np.stack([a[:, 0], a[:, 2], -a[:, 1]], axis=1)  # noqa: E731
    return rot(positions) * SCALE, rot(normals)


def build_part(groups, segments):
    ids = [p for g in groups for p in td.GROUPS[g]]
    pos, nrm, tri = tessellate(ids, segments)
    pos, nrm, tri = weld(pos, nrm, tri)
    return to_gltf_frame(pos, nrm) + (tri,)


def main() -> None:
    ap = gw.OneLineParser(prog=PROG, description="Tessellate the Utah teapot into a glTF scene.")
    ap.add_argument("--out", default=gw.asset_path("teapot.gltf"), help="output .gltf (the .bin goes beside it)")
    ap.add_argument("--segments", type=int, default=16, help="samples per patch edge, 2..64 (default 16)")
    args = ap.parse_args()
    if not 2 <= args.segments <= 64:
        raise ValueError(f"--segments must be in 2..64, got {args.segments}")

    b = gw.GltfBuilder("make_teapot.py")
    # Double-sided: the gap round the lid and the open spout show the inside of the surface.
    body_mat = b.material("body", 80, (0.80, 0.36, 0.22), double_sided=True)
    lid_mat = b.material("lid", 256, (0.25, 0.42, 0.78), double_sided=True)
    parts, nv, nt = [], 0, 0
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for groups, mat in ((BODY_GROUPS, body_mat), (("lid",), lid_mat)):
        pos, nrm, tri = build_part(groups, args.segments)
        parts.append((b.geometry(pos, nrm, tri), mat))
        nv, nt = nv + len(pos), nt + len(tri)
        lo, hi = np.minimum(lo, pos.min(axis=0)), np.maximum(hi, pos.max(axis=0))
    teapot = b.node("teapot", mesh=b.mesh("teapot", parts))
    eye, target = gw.frame_box(lo.tolist(), hi.tolist(), (0.3, 0.45, 1.0), 0.6)
    camera = b.camera("camera", eye, target, 0.6)
    light = b.directional_light("key_light", (0.4, -0.7, -0.6), 3.0)  # from upper left, in front
    b.scene("teapot", [teapot, camera, light])
    b.write(args.out)
    print(f"{PROG}: wrote {args.out}: {nv} vertices, {nt} triangles, 2 materials")


if __name__ == "__main__":
    gw.run(PROG, main)
