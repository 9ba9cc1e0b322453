#!/usr/bin/env python3
"""Check the committed glTF assets: they match their generators byte for byte, are structurally valid, and the
teapot and robot have the shape they should. Stdlib + numpy only.

Usage: check_assets.py    (run with the project's .venv python; exit 0 all passed, 1 a check failed)
Last line of output: "N passed, M failed".
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
ASSETS = os.path.join(ROOT, "assets")
TOOLS = os.path.join(ROOT, "tools")
SCENES = ("teapot", "robot", "sphere", "spheres")
GENERATORS = {  # script -> extra arguments, given the temporary output folder
    "make_teapot.py": lambda d: ["--out", os.path.join(d, "teapot.gltf")],
    "make_robot.py": lambda d: ["--out", os.path.join(d, "robot.gltf")],
    "make_sphere.py": lambda d: ["--out", os.path.join(d, "sphere.gltf"), "--out-row", os.path.join(d, "spheres.gltf")],
}
COMPONENT = {5126: ("<f4", 4), 5125: ("<u4", 4), 5123: ("<u2", 2), 5121: ("u1", 1)}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
SCALE = 1.0 / 3.0  # make_teapot: Newell units -> glTF, after (x, y, z) -> (x, z, -y)

results: list[tuple[str, str | None]] = []


def check(name):
    def wrap(fn):
        try:
            fn()
            results.append((name, None))
        except Exception as e:  # a check failing for any reason is a failure, not a crash
            results.append((name, f"{type(e).__name__}: {e}"))
        return fn
    return wrap


def expect(cond, msg):
    if not cond:
        raise AssertionError(msg)


class Gltf:
    """A loaded .gltf with its .bin and accessor reading."""

    def __init__(self, path):
        with open(path, encoding="utf-8") as f:
            self.doc = json.load(f)
        buf = self.doc["buffers"][0]
        with open(os.path.join(os.path.dirname(path), buf["uri"]), "rb") as f:
            self.blob = f.read()

    def get(self, key):
        return self.doc.get(key, [])

    def accessor(self, i):
        a = self.doc["accessors"][i]
        view = self.doc["bufferViews"][a["bufferView"]]
        dtype, _ = COMPONENT[a["componentType"]]
        k = WIDTH[a["type"]]
        data = np.frombuffer(self.blob, dtype, a["count"] * k, view.get("byteOffset", 0) + a.get("byteOffset", 0))
        return data.reshape(a["count"], k) if k > 1 else data

    def primitives(self):
        for m in self.get("meshes"):
            yield from m["primitives"]

    def world_nodes(self):
        """(node, world translation) for every node reached from the scene; only translations are used here."""
        out = []

        def walk(i, t):
            n = self.doc["nodes"][i]
            expect("scale" not in n and "matrix" not in n, f"node {i}: unexpected scale/matrix")
            t = t + np.array(n.get("translation", [0.0, 0.0, 0.0]))
            out.append((n, t))
            for c in n.get("children", []):
                walk(c, t)
        for i in self.doc["scenes"][self.doc.get("scene", 0)]["nodes"]:
            walk(i, np.zeros(3))
        return out


def shininess_to_roughness(n):
    return math.sqrt(math.sqrt(2.0 / (n + 2.0)))


def rotate(q, v):
    x, y, z, w = q
    u = np.array([x, y, z])
    v = np.asarray(v, dtype=float)
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


# --- 1. generators reproduce the committed assets ------------------------------------------------------------

tmp = tempfile.TemporaryDirectory()
for script, extra in GENERATORS.items():
    @check(f"{script} runs (exit 0, one summary line)")
    def _(script=script, extra=extra):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, script)] + extra(tmp.name),
                           capture_output=True, text=True, timeout=120)
        expect(r.returncode == 0, f"exit {r.returncode}: {r.stderr.strip()}")
        expect(len(r.stdout.strip().splitlines()) == 1, f"summary not one line: {r.stdout!r}")

for scene in SCENES:
    for ext in (".gltf", ".bin"):
        @check(f"assets/{scene}{ext} is byte-identical to its regeneration")
        def _(name=scene + ext):
            with open(os.path.join(ASSETS, name), "rb") as a, open(os.path.join(tmp.name, name), "rb") as b:
                expect(a.read() == b.read(), "differs: re-run the generator and commit the result")


@check("generators reject bad usage with exit 2 and a one-line message")
def _():
    for args in (["make_teapot.py", "--segments", "1"], ["make_robot.py", "--bogus"],
                 ["make_sphere.py", "--out", os.path.join(tmp.name, "no", "such", "dir", "x.gltf")]):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, args[0])] + args[1:],
                           capture_output=True, text=True, timeout=60)
        expect(r.returncode == 2, f"{args}: exit {r.returncode}")
        expect(len(r.stderr.strip().splitlines()) == 1, f"{args}: stderr {r.stderr!r}")


# --- 2. structure ------------------------------------------------------------------------------------------------

def validate(g: Gltf, name: str):
    d = g.doc
    expect(d["asset"]["version"] == "2.0", "asset.version")
    expect(d["asset"]["generator"].startswith("fcomb tools/make_"), "asset.generator")
    expect(len(d["buffers"]) == 1 and d["buffers"][0]["byteLength"] == len(g.blob), "buffer length != .bin size")
    for i, v in enumerate(d["bufferViews"]):
        off = v.get("byteOffset", 0)
        expect(off % 4 == 0 and off + v["byteLength"] <= len(g.blob), f"bufferView {i} outside buffer or unaligned")
    for i, a in enumerate(d["accessors"]):
        v = d["bufferViews"][a["bufferView"]]
        _, size = COMPONENT[a["componentType"]]
        elem = size * WIDTH[a["type"]]
        stride = v.get("byteStride", elem)
        off = a.get("byteOffset", 0)
        expect(off % size == 0, f"accessor {i} misaligned")
        expect(off + stride * (a["count"] - 1) + elem <= v["byteLength"], f"accessor {i} overruns its bufferView")
        data = g.accessor(i).reshape(a["count"], -1)
        if a["componentType"] == 5126:
            expect(np.isfinite(data).all(), f"accessor {i} has NaN/inf")
        for key, fn in (("min", np.min), ("max", np.max)):
            if key in a:
                expect(np.array_equal(np.array(a[key], dtype=data.dtype), fn(data, axis=0)), f"accessor {i} {key} wrong")
    for p in g.primitives():
        pos, nrm = p["attributes"]["POSITION"], p["attributes"]["NORMAL"]
        expect("min" in d["accessors"][pos] and "max" in d["accessors"][pos], "POSITION without min/max")
        count = d["accessors"][pos]["count"]
        expect(d["accessors"][nrm]["count"] == count, "NORMAL count != POSITION count")
        expect(p.get("mode", 4) == 4 and 0 <= p["material"] < len(d["materials"]), "primitive mode/material")
        idx = g.accessor(p["indices"]).astype(np.int64)
        expect(idx.size % 3 == 0 and idx.max() < count, "indices out of range")
        n = g.accessor(nrm).astype(np.float64)
        expect(np.abs(np.linalg.norm(n, axis=1) - 1.0).max() < 1e-3, "normal not unit length")
        # Winding: each triangle's geometric normal must agree with its vertex normals (counter-clockwise front).
        tri = idx.reshape(-1, 3)
        expect(((tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])).all(),
               "degenerate triangle")
        P = g.accessor(pos).astype(np.float64)[tri]
        face = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
        big = np.linalg.norm(face, axis=1) > 1e-12
        agree = np.einsum("ij,ij->i", face, n[tri].sum(axis=1)) > 0
        expect(agree[big].all(), f"{int((~agree[big]).sum())} triangles wound against their normals")
    colors = []
    for m in d["materials"]:
        n = m["extras"]["fcomb"]["shininess"]
        pbr = m["pbrMetallicRoughness"]
        expect(isinstance(n, (int, float)) and n >= 1, f"{m.get('name')}: shininess {n}")
        expect(m["name"].endswith(f"_n{n}"), f"{m['name']}: name does not carry n = {n}")
        expect(pbr["metallicFactor"] == 0, f"{m['name']}: metallicFactor")
        expect(abs(pbr["roughnessFactor"] - shininess_to_roughness(n)) < 1e-6, f"{m['name']}: roughness mapping")
        colors.append(tuple(pbr["baseColorFactor"]))
    expect(len(set(colors)) == len(colors), "material colours not distinct")
    for n, _ in g.world_nodes():
        for key, table in (("mesh", "meshes"), ("camera", "cameras")):
            expect(key not in n or 0 <= n[key] < len(d[table]), f"node {n.get('name')}: bad {key}")


loaded: dict[str, Gltf] = {}
for scene in SCENES:
    @check(f"{scene}.gltf is structurally valid")
    def _(scene=scene):
        loaded[scene] = Gltf(os.path.join(ASSETS, scene + ".gltf"))
        validate(loaded[scene], scene)


def check_light_and_camera(g: Gltf):
    d = g.doc
    expect("KHR_lights_punctual" in d.get("extensionsUsed", []), "KHR_lights_punctual not in extensionsUsed")
    lights = d["extensions"]["KHR_lights_punctual"]["lights"]
    nodes = g.world_nodes()
    lit = [(n, lights[n["extensions"]["KHR_lights_punctual"]["light"]]) for n, _ in nodes if "extensions" in n]
    expect(len(lit) == 1 and lit[0][1]["type"] == "directional", "want one directional light node")
    expect(abs(lit[0][1]["intensity"] - 3.0) < 1e-9 and lit[0][1]["color"] == [1.0, 1.0, 1.0], "light colour/intensity")
    ldir = rotate(lit[0][0]["rotation"], [0, 0, -1])
    expect(ldir[0] > 0 and ldir[1] < 0 and ldir[2] < 0, f"light should shine down, rightwards, away from camera: {ldir}")
    cams = [(n, t) for n, t in nodes if "camera" in n]
    expect(len(cams) == 1, "want one camera node")
    cam_node, eye = cams[0]
    expect(abs(d["cameras"][cam_node["camera"]]["perspective"]["yfov"] - 0.6) < 1e-9, "yfov")
    lo = np.full(3, np.inf)
    hi = -lo
    for n, t in nodes:
        if "mesh" in n:
            for p in d["meshes"][n["mesh"]]["primitives"]:
                a = d["accessors"][p["attributes"]["POSITION"]]
                lo, hi = np.minimum(lo, np.array(a["min"]) + t), np.maximum(hi, np.array(a["max"]) + t)
    centre = (lo + hi) / 2
    fwd = rotate(cam_node["rotation"], [0, 0, -1])
    to_c = (centre - eye) / np.linalg.norm(centre - eye)
    expect(fwd @ to_c > 1 - 1e-6, "camera does not look at the object's centre")
    expect(np.linalg.norm(centre - eye) > np.linalg.norm(hi - lo) / 2, "camera inside the object's bounds")


for scene in ("teapot", "robot", "spheres"):
    @check(f"{scene}.gltf has the key light and a camera on the object's centre")
    def _(scene=scene):
        check_light_and_camera(loaded[scene])


@check("sphere.gltf: unit sphere at the origin, smooth, no camera, no light")
def _():
    g = loaded["sphere"]
    expect(not g.get("cameras") and "extensionsUsed" not in g.doc and "extensions" not in g.doc, "camera/light present")
    expect(len(g.get("meshes")) == 1 and all("translation" not in n for n in g.get("nodes")), "one mesh at the origin")
    p = next(g.primitives())
    pos = g.accessor(p["attributes"]["POSITION"]).astype(np.float64)
    nrm = g.accessor(p["attributes"]["NORMAL"]).astype(np.float64)
    expect(np.abs(np.linalg.norm(pos, axis=1) - 1.0).max() < 1e-6, "not radius 1")
    expect(np.abs(pos - nrm).max() < 1e-6, "normals not radial (smooth)")
    expect(len(pos) >= 64 * 31, f"only {len(pos)} vertices")


@check("spheres.gltf: four spheres in a row, n = 5, 36, 80, 256")
def _():
    g = loaded["spheres"]
    spheres = [(n, t) for n, t in g.world_nodes() if "mesh" in n]
    expect(len(spheres) == 4, "want 4 sphere nodes")
    xs = [t[0] for _, t in spheres]
    expect(xs == sorted(xs) and all(abs(t[1]) < 1e-9 and abs(t[2]) < 1e-9 for _, t in spheres), "not a row along x")
    ns = [g.doc["materials"][g.doc["meshes"][n["mesh"]]["primitives"][0]["material"]]["extras"]["fcomb"]["shininess"]
          for n, _ in spheres]
    expect(ns == [5, 36, 80, 256], f"shininess {ns}")


@check("robot.gltf: at least 10 parts, each its own node and mesh, at least 4 materials")
def _():
    g = loaded["robot"]
    parts = [n for n, _ in g.world_nodes() if "mesh" in n]
    expect(len(parts) >= 10, f"only {len(parts)} parts")
    expect(len({n["mesh"] for n in parts}) == len(parts), "parts share a mesh")
    expect(len(g.doc["materials"]) >= 4, "fewer than 4 materials")
    names = {n["name"] for n in parts}
    for want in ("torso", "head", "eye_l", "eye_r", "knee_l", "elbow_r", "shoulder_l", "antenna_tip"):
        expect(want in names, f"missing part {want}")
    lo = min(np.array(g.doc["accessors"][g.doc["meshes"][n["mesh"]]["primitives"][0]["attributes"]["POSITION"]]["min"])[1]
             + t[1] for n, t in g.world_nodes() if "mesh" in n)
    expect(abs(lo) < 1e-6, f"feet not on y = 0 (lowest point {lo})")


# --- 3. the teapot's known dimensions (notes: Z-up, z in [0, 3.15], radius 2.0 at z = 0.9, handle to x = -3.0,
# spout towards x = 3.525). In the asset: Y-up via (x, y, z) -> (x, z, -y), scaled by 1/3, so expect
# y in [0, 1.05], radius 2/3 at y = 0.3, handle to x = -1. The spout's 3.525 is its outermost control point, which
# the surface does not reach: the lip's furthest point is x = 3.43408 (1.14469 here), the 16-segment mesh 1.14450.

@check("teapot_data: 32 patches x 16 indices over 306 points, Z-up extents from the notes")
def _():
    sys.path.insert(0, TOOLS)
    import teapot_data as td
    pts = np.array(td.POINTS)
    expect(len(td.PATCHES) == 32 and all(len(p) == 16 for p in td.PATCHES) and len(pts) == 306, "counts")
    expect(max(max(p) for p in td.PATCHES) < 306 and sorted(i for r in td.GROUPS.values() for i in r) == list(range(32)),
           "indices / groups")
    expect(pts[:, 2].min() == 0.0 and pts[:, 2].max() == 3.15, "z range not [0, 3.15]")
    expect(pts[:, 0].min() == -3.0 and pts[:, 0].max() == 3.525, "x range not [-3, 3.525]")
    # Patch corners lie on the surface; the widest body corners are the radius-2.0 ring at z = 0.9.
    corners = pts[[td.PATCHES[p][k] for p in td.GROUPS["body"] for k in (0, 3, 12, 15)]]
    r = np.hypot(corners[:, 0], corners[:, 1])
    expect(r.max() == 2.0 and set(corners[r == 2.0, 2]) == {0.9}, "body radius 2.0 not at z = 0.9")


@check("teapot.gltf: Y-up, scaled 1/3, known dimensions and pole normals")
def _():
    g = loaded["teapot"]
    prims = list(g.primitives())
    expect(len(prims) == 2, "want body and lid primitives")
    read = lambda p, k: g.accessor(p["attributes"][k]).astype(np.float64)  # noqa: E731
    body_p, body_n = read(prims[0], "POSITION"), read(prims[0], "NORMAL")
    lid_p, lid_n = read(prims[1], "POSITION"), read(prims[1], "NORMAL")
    allp = np.concatenate([body_p, lid_p])
    tris = sum(g.doc["accessors"][p["indices"]]["count"] // 3 for p in prims)
    expect(tris == 32 * 2 * 16 * 16 - 8 * 16, f"{tris} triangles, want 16256 (16 segments, pole slivers removed)")
    tol = 1e-6
    expect(abs(allp[:, 1].min()) < tol and abs(lid_p[:, 1].max() - 3.15 * SCALE) < tol, "y range not [0, 1.05]")
    expect(abs(allp[:, 0].min() + 3.0 * SCALE) < tol, f"handle x min {allp[:, 0].min()} != -1")
    expect(abs(allp[:, 2]).max() < 2.0 * SCALE + tol, "z extent beyond the body radius")
    xmax = allp[:, 0].max()
    expect(abs(xmax - 3.43351 * SCALE) < 1e-4 and xmax < 3.525 * SCALE, f"spout tip x {xmax}")
    tip = body_p[body_p[:, 0].argmax()]
    expect(tip[1] > 2.4 * SCALE, "spout tip not above the rim: orientation wrong?")
    i = body_p[:, 0].argmin()
    expect(body_n[i] @ [-1, 0, 0] > 0.999, "handle's outer normal should point to -x")
    # Radius 2.0 at z = 0.9 (y = 0.3 here), away from the handle and spout (|z| <= 0.22 in this frame). Exact on
    # the axes; between them the cubic quarter-circles (tangent factor 0.56) bulge by up to 0.41 %.
    away = np.abs(body_p[:, 2]) > 0.25
    ring = away & (np.abs(body_p[:, 1] - 0.9 * SCALE) < tol)
    radius = np.hypot(body_p[:, 0], body_p[:, 2])
    on_axis = ring & (np.abs(body_p[:, 0]) < tol)
    expect(on_axis.sum() == 2 and np.abs(radius[on_axis] - 2.0 * SCALE).max() < 1e-6, "radius at y = 0.3 not 2/3")
    expect(ring.sum() >= 16 and radius[ring].min() > 2.0 * SCALE - 1e-6, "ring at y = 0.3 inside radius 2/3")
    expect(radius[away].max() < 2.0 * SCALE * 1.0045, "body wider than radius 2/3 (+0.45 %)")
    expect(np.all(np.abs(body_n[ring] @ np.array([0.0, 1.0, 0.0])) < 1e-3), "equator normals not horizontal")
    top = lid_p[:, 1].argmax()
    expect(np.abs(lid_n[top] - [0, 1, 0]).max() < 1e-6, f"lid pole normal {lid_n[top]}")
    bottom = np.where(np.linalg.norm(body_p, axis=1) < tol)[0]
    expect(len(bottom) == 1 and np.abs(body_n[bottom[0]] - [0, -1, 0]).max() < 1e-6, "bottom pole normal/weld")
    lid_mat, body_mat = (g.doc["materials"][p["material"]]["extras"]["fcomb"]["shininess"] for p in (prims[1], prims[0]))
    expect(lid_mat != body_mat, "lid and body share a shininess")


passed = sum(1 for _, err in results if err is None)
for name, err in results:
    print(f"{'ok  ' if err is None else 'FAIL'} {name}" + (f": {err}" if err else ""))
tmp.cleanup()
print(f"{passed} passed, {len(results) - passed} failed")
sys.exit(0 if passed == len(results) else 1)
