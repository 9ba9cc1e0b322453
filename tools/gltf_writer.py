"""Shared glTF 2.0 writer for the fcomb asset generators (make_teapot, make_robot, make_sphere).

Writes a .gltf (JSON, indent 1) plus a separate .bin. Output is deterministic: no timestamps, insertion-ordered JSON,
every bufferView padded to 4 bytes, one bufferView per accessor. Also holds the few helpers the generators share:
materials from a Blinn-Phong exponent, look-at rotations, camera framing and the command-line plumbing.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

import numpy as np

from fcomb_tools import write_atomically

FLOAT, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
LIGHTS_EXT = "KHR_lights_punctual"


def roughness_from_shininess(n: float) -> float:
    """Beckmann/Blinn-Phong correspondence: alpha = sqrt(2/(n+2)), glTF roughness r = sqrt(alpha).

    Rounded to 6 decimals to keep the JSON tidy; renderers that know fcomb read the exact n from extras.
    """
    return round(math.sqrt(math.sqrt(2.0 / (n + 2.0))), 6)


def _vec(v) -> list[float]:
    return [float(x) for x in v]


def _normalize(v):
    length = math.sqrt(sum(x * x for x in v))
    return [x / length for x in v]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def look_rotation(forward, up=(0.0, 1.0, 0.0)) -> list[float]:
    """Unit quaternion [x, y, z, w] turning a glTF camera/light (looks along local -Z, up +Y) to face `forward`."""
    f = _normalize(forward)
    r = _normalize(_cross(f, up))
    u = _cross(r, f)
    b = [-x for x in f]  # local +Z
    m = [[r[0], u[0], b[0]], [r[1], u[1], b[1]], [r[2], u[2], b[2]]]  # columns: local X, Y, Z in world
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0.0:  # Shepperd's method: pick the largest pivot so the square root stays well conditioned
        s = math.sqrt(tr + 1.0) * 2.0
        q = [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2.0
        q = [0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2.0
        q = [(m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    else:
        s = math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2.0
        q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s, (m[1][0] - m[0][1]) / s]
    return [round(x, 9) + 0.0 for x in _normalize(q)]  # + 0.0 turns -0.0 into 0.0


def frame_box(bmin, bmax, view_dir, yfov: float, margin: float = 1.1):
    """Eye position looking at the box centre from `view_dir` (centre -> eye) with every corner inside a square
    frustum of vertical fov `yfov` (square, so any viewport at least as wide as tall also fits). Returns (eye, target)."""
    c = [(a + b) * 0.5 for a, b in zip(bmin, bmax)]
    back = _normalize(view_dir)
    right = _normalize(_cross([-x for x in back], [0.0, 1.0, 0.0]))
    up = _cross(back, right)
    limit = math.tan(yfov * 0.5) / margin
    corners = [[(bmin, bmax)[(k >> i) & 1][i] - c[i] for i in range(3)] for k in range(8)]

    def fits(d):
        for p in corners:
            depth = d - sum(p[i] * back[i] for i in range(3))
            if depth <= 0.0:
                return False
            for axis in (right, up):
                if abs(sum(p[i] * axis[i] for i in range(3))) > limit * depth:
                    return False
        return True

    lo, hi = 0.0, 1000.0
    for _ in range(60):  # bisection on the distance: deterministic and plenty precise
        mid = (lo + hi) * 0.5
        lo, hi = (lo, mid) if fits(mid) else (mid, hi)
    eye = [round(c[i] + back[i] * hi, 6) + 0.0 for i in range(3)]
    return eye, [round(x, 6) + 0.0 for x in c]


class GltfBuilder:
    """Accumulates glTF objects and one binary buffer; `write` emits both files."""

    def __init__(self, script: str):
        self.gltf: dict = {"asset": {"version": "2.0", "generator": f"fcomb tools/{script}"}}
        self.lists: dict[str, list] = {k: [] for k in (
            "scenes", "nodes", "cameras", "meshes", "materials", "accessors", "bufferViews")}
        self.lights: list = []
        self.blob = bytearray()

    def _add(self, kind: str, obj: dict) -> int:
        self.lists[kind].append(obj)
        return len(self.lists[kind]) - 1

    def _view(self, data: bytes, target: int) -> int:
        view = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data), "target": target}
        self.blob += data
        self.blob += b"\0" * (-len(self.blob) % 4)  # keep every view (and the buffer) 4-byte aligned
        return self._add("bufferViews", view)

    def accessor_vec3(self, values) -> int:
        a = np.ascontiguousarray(values, dtype="<f4").reshape(-1, 3)
        if not np.isfinite(a).all():
            raise ValueError("non-finite vertex data")
        return self._add("accessors", {
            "bufferView": self._view(a.tobytes(), ARRAY_BUFFER), "componentType": FLOAT,
            "count": int(a.shape[0]), "type": "VEC3", "min": _vec(a.min(axis=0)), "max": _vec(a.max(axis=0))})

    def accessor_indices(self, indices, vertex_count: int) -> int:
        i = np.asarray(indices, dtype=np.int64).reshape(-1)
        if i.size == 0 or i.size % 3 or i.min() < 0 or i.max() >= vertex_count:
            raise ValueError("bad triangle indices")
        # 16-bit where it fits (smaller, and what most meshes use), 32-bit otherwise.
        dtype, ctype = ("<u2", UNSIGNED_SHORT) if vertex_count <= 65535 else ("<u4", UNSIGNED_INT)
        a = i.astype(dtype)
        return self._add("accessors", {
            "bufferView": self._view(a.tobytes(), ELEMENT_ARRAY_BUFFER), "componentType": ctype,
            "count": int(a.size), "type": "SCALAR", "min": [int(a.min())], "max": [int(a.max())]})

    def geometry(self, positions, normals, indices) -> dict:
        """Accessors of one triangle list; the returned dict can be shared by several meshes."""
        pos = self.accessor_vec3(positions)
        nrm = self.accessor_vec3(normals)
        count = self.lists["accessors"][pos]["count"]
        if self.lists["accessors"][nrm]["count"] != count:
            raise ValueError("position/normal count mismatch")
        return {"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": self.accessor_indices(indices, count)}

    def material(self, role: str, n: float, color, double_sided: bool = False) -> int:
        """Material named `<role>_n<n>`, exact exponent in extras.fcomb.shininess, roughness from the mapping."""
        n_json = int(n) if float(n).is_integer() else float(n)
        mat = {"name": f"{role}_n{n_json}", "pbrMetallicRoughness": {
            "baseColorFactor": _vec(list(color) + [1.0]), "metallicFactor": 0.0,
            "roughnessFactor": roughness_from_shininess(n)}}
        if double_sided:
            mat["doubleSided"] = True
        mat["extras"] = {"fcomb": {"shininess": n_json}}
        return self._add("materials", mat)

    def mesh(self, name: str, parts) -> int:
        """`parts`: list of (geometry dict, material index), one primitive each."""
        prims = [{"attributes": dict(g["attributes"]), "indices": g["indices"], "material": m, "mode": 4}
                 for g, m in parts]
        return self._add("meshes", {"name": name, "primitives": prims})

    def node(self, name: str, mesh: int | None = None, translation=None, rotation=None, children=None) -> int:
        node: dict = {"name": name}
        if mesh is not None:
            node["mesh"] = mesh
        if translation is not None:
            node["translation"] = _vec(translation)
        if rotation is not None:
            node["rotation"] = _vec(rotation)
        if children:
            node["children"] = list(children)
        return self._add("nodes", node)

    def camera(self, name: str, eye, target, yfov: float = 0.6) -> int:
        """Perspective camera node at `eye` looking at `target`; aspect ratio left to the viewport."""
        dist = math.dist(eye, target)
        cam = self._add("cameras", {"name": name, "type": "perspective", "perspective": {
            "yfov": yfov, "znear": round(max(0.01, dist * 0.05), 6), "zfar": round(dist * 10.0, 6)}})
        fwd = [t - e for t, e in zip(target, eye)]
        node = self.node(name, translation=eye, rotation=look_rotation(fwd))
        self.lists["nodes"][node]["camera"] = cam
        return node

    def directional_light(self, name: str, direction, intensity: float = 3.0, color=(1.0, 1.0, 1.0)) -> int:
        """KHR_lights_punctual directional light node shining along `direction` (the node's local -Z)."""
        self.lights.append({"name": name, "type": "directional", "color": _vec(color), "intensity": float(intensity)})
        node = self.node(name, rotation=look_rotation(direction))
        self.lists["nodes"][node]["extensions"] = {LIGHTS_EXT: {"light": len(self.lights) - 1}}
        return node

    def scene(self, name: str, nodes) -> int:
        return self._add("scenes", {"name": name, "nodes": list(nodes)})

    def write(self, gltf_path: str) -> None:
        """Write <stem>.bin then the .gltf beside it, each through a temporary file renamed into place."""
        if not gltf_path.endswith(".gltf"):
            raise ValueError(f"output must end in .gltf: {gltf_path}")
        bin_path = gltf_path[: -len(".gltf")] + ".bin"
        doc = dict(self.gltf)
        if self.lights:
            doc["extensionsUsed"] = [LIGHTS_EXT]
            doc["extensions"] = {LIGHTS_EXT: {"lights": self.lights}}
        doc["scene"] = 0
        for kind, items in self.lists.items():
            if items:
                doc[kind] = items
        doc["buffers"] = [{"uri": os.path.basename(bin_path), "byteLength": len(self.blob)}]
        text = json.dumps(doc, indent=1, allow_nan=False) + "\n"
        _atomic_write(bin_path, bytes(self.blob))
        _atomic_write(gltf_path, text.encode("utf-8"))


def _atomic_write(path: str, data: bytes) -> None:
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise ValueError(f"output directory does not exist: {directory}")
    write_atomically(path, data)


# --- command-line plumbing shared by the generators -------------------------------------------------------

ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets")


def asset_path(name: str) -> str:
    return os.path.normpath(os.path.join(ASSETS, name))


class OneLineParser(argparse.ArgumentParser):
    """argparse that reports usage errors as one line and exits 2, like the rest of fcomb."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def run(prog: str, main) -> None:
    """Run `main()`; turn expected failures into a one-line message and exit status 2."""
    try:
        main()
    except (OSError, ValueError) as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        sys.exit(2)
    sys.exit(0)
