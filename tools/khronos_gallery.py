#!/usr/bin/env python3
"""Render the shared Khronos sample assets (../shared/scenes/khronos/, each with its licence and the collection's
reference screenshot) with `fcomb render`'s defaults, and put each beside its screenshot in one gallery sheet.

  khronos_gallery.py FCOMB OUT [--assets DIR] [--size N] [--check]

For each asset folder DIR/<name>/ (glTF/<file>.gltf, screenshot/screenshot.*), OUT/<name>.png is fcomb's render
(one fixed view: `--view auto`, N x N pixels, default 384), OUT/<name>.json its render JSON, and OUT/gallery.png
the sheet (fcomb left, the screenshot right, one row per asset, labelled), OUT/gallery.json the measures below.
The screenshots are rendered by the collection's viewers with image-based lighting: a look to compare with, not
pixels to match.

Measures, per asset, over the object's pixels (those that differ from the background colour of the corners): `bright`, the share whose sRGB
luminance (Rec. 709 weights on the encoded values) is above 0.85 (washed out), and `dark`, the share below 0.1.
--check exits 1 when a check fails: every asset renders; on each asset with a metallicRoughnessTexture or a
baseColorTexture, bright <= max(10 %, its base colours' bright + 5 %), the base colours' being a render with no
lights and a white environment of radiance 1 (assets whose textures are white are bright in their own reference); TextureCoordinateTest's black checkers stay dark (dark >= 1 % of its object);
MetalRoughSpheresNoTextures' metal half (the upper rows, where metallicFactor is 1) is darker away from the
highlights than its dielectric half (median luminance); every asset's render JSON names its shading mode gltf.
Exit codes: 0 success, 1 a check failed, 2 bad usage or input (no assets, fcomb failed to start), 77 skipped (the
shared assets are absent).
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys

from fcomb_tools import atomic_path, write_atomically

SKIP = 77


def find_assets(root):
    out = []
    for d in sorted(p for p in pathlib.Path(root).iterdir() if p.is_dir()):
        gltf = sorted((d / "glTF").glob("*.gltf"))
        shots = sorted((d / "screenshot").glob("screenshot.*"))
        if gltf:
            out.append((d.name, gltf[0], shots[0] if shots else None))
    return out


def luminance(rgb):
    return 0.2126 * rgb[..., 0] + 0.7152 * rgb[..., 1] + 0.0722 * rgb[..., 2]


def measure(png):
    import matplotlib.image as mpimg
    import numpy as np
    img = mpimg.imread(png)[..., :3]  # float in [0, 1]
    lum = luminance(img)
    # The object is what differs from the background, the uniform colour of the image's corners (the framing keeps
    # a margin, so no corner is the object's).
    background = np.median(np.stack([img[0, 0], img[0, -1], img[-1, 0], img[-1, -1]]), axis=0)
    mask = np.abs(img - background).max(axis=-1) > 1.5 / 255
    count = int(mask.sum())
    if count == 0:
        return {"object_pixels": 0, "bright": 0.0, "dark": 0.0}, img, mask, lum
    return ({"object_pixels": count, "bright": float((lum[mask] > 0.85).mean()),
             "dark": float((lum[mask] < 0.1).mean())}, img, mask, lum)


def uses_textures(gltf):
    doc = json.loads(pathlib.Path(gltf).read_text())
    for m in doc.get("materials", []):
        pbr = m.get("pbrMetallicRoughness", {})
        if "metallicRoughnessTexture" in pbr or "baseColorTexture" in pbr:
            return True
    return False


def gallery(rows, out_png, per_row=2):
    """Pairs (fcomb, screenshot), `per_row` pairs to a row, each tile labelled."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    lines = (len(rows) + per_row - 1) // per_row
    fig, axes = plt.subplots(lines, 2 * per_row, figsize=(3.2 * per_row, 1.75 * lines), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for i, (name, render, shot, m) in enumerate(rows):
        for c, (path, title) in enumerate(((render, f"{name}\nfcomb, bright {100 * m['bright']:.1f} %"),
                                           (shot, "Khronos screenshot (IBL)"))):
            ax = axes[i // per_row][2 * (i % per_row) + c]
            ax.set_title(title, fontsize=6)
            if path is not None:
                img = mpimg.imread(path)
                ax.imshow(img[..., :3] if img.ndim == 3 else img)
    fig.tight_layout(pad=0.3)
    with atomic_path(out_png) as tmp:
        fig.savefig(tmp, dpi=150, format="png")
    plt.close(fig)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fcomb")
    ap.add_argument("out")
    ap.add_argument("--assets", default=str(pathlib.Path(__file__).resolve().parents[2] / "shared/scenes/khronos"))
    ap.add_argument("--size", type=int, default=384)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--render-args", default="", help="more options for the render measured (not the base-colour one), space-separated; e.g. "
                    "--shading paper shows the checks fail")
    try:
        a = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    if not pathlib.Path(a.assets).is_dir():
        print(f"khronos_gallery: skipped: {a.assets} is absent (the shared Khronos assets)")
        return SKIP
    if not (16 <= a.size <= 4096):
        print("khronos_gallery: error: --size must be in [16, 4096]", file=sys.stderr)
        return 2
    assets = find_assets(a.assets)
    if not assets:
        print(f"khronos_gallery: error: no glTF assets under {a.assets}", file=sys.stderr)
        return 2
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    failures, rows, measures = [], [], {}
    for name, gltf, shot in assets:
        png, js = out / f"{name}.png", out / f"{name}.json"
        base_png = out / f".{name}.base.png"

        def render(target, extra):
            return subprocess.run([a.fcomb, "render", str(gltf), "--width", str(a.size), "--height", str(a.size),
                                   "--out", str(target)] + extra, capture_output=True, text=True, timeout=600)
        try:
            r = render(png, ["--json", str(js)] + a.render_args.split())
            # The asset's own colours: no lights, a white environment of radiance 1 (so the diffuse term is the
            # base colour and the specular only Fresnel's F0 at most): what a render may be as bright as.
            rb = render(base_png, ["--light-intensity", "0", "--ambient", "1", "--default-lights", "key"])
        except OSError as e:
            print(f"khronos_gallery: error: {a.fcomb}: {e}", file=sys.stderr)
            return 2
        if r.returncode != 0 or rb.returncode != 0:
            bad = r if r.returncode != 0 else rb
            failures.append(f"{name}: fcomb render exit {bad.returncode}: {bad.stderr.strip().splitlines()[-1:]}")
            continue
        m, img, mask, lum = measure(png)
        base, _, base_mask, base_lum = measure(base_png)
        base_png.unlink()
        m["bright_base_colours"] = base["bright"]
        mode = json.loads(js.read_text()).get("shading", {}).get("mode")
        m["shading_mode"] = mode
        m["textured"] = uses_textures(gltf)
        m["warnings"] = [line for line in r.stderr.splitlines() if "warning" in line]
        measures[name] = m
        rows.append((name, png, shot, m))
        print(f"{name}: object {m['object_pixels']} px, bright {100 * m['bright']:.1f} % (base colours "
              f"{100 * m['bright_base_colours']:.1f} %), dark {100 * m['dark']:.1f} %")
        if mode != "gltf":
            failures.append(f"{name}: render JSON says shading mode {mode}, not gltf")
        if m["object_pixels"] == 0:
            failures.append(f"{name}: nothing rendered")
        limit = max(0.10, m["bright_base_colours"] + 0.05)
        if m["textured"] and m["bright"] > limit:
            failures.append(f"{name}: {100 * m['bright']:.1f} % of the object above 0.85 luminance, more than "
                            f"{100 * limit:.1f} % (washed out; its base colours alone: "
                            f"{100 * m['bright_base_colours']:.1f} %)")
        if name == "TextureCoordinateTest" and m["dark"] < 0.01:
            failures.append(f"{name}: black checkers not dark ({100 * m['dark']:.2f} % below 0.1)")
        if name == "MetalRoughSpheresNoTextures" and m["object_pixels"]:
            import numpy as np
            h = lum.shape[0]
            rows_idx = np.nonzero(mask.any(axis=1))[0]
            top, bottom = rows_idx.min(), rows_idx.max()
            mid = (top + bottom) // 2
            upper = lum[:mid][mask[:mid]]
            lower = lum[mid:][mask[mid:]]
            m["metal_median"] = float(np.median(upper)) if upper.size else None
            m["dielectric_median"] = float(np.median(lower)) if lower.size else None
            if not (upper.size and lower.size and np.median(upper) < np.median(lower)):
                failures.append(f"{name}: the metal half is not darker than the dielectric half away from the "
                                f"highlights ({m['metal_median']} vs {m['dielectric_median']}, image height {h})")
    if rows:
        gallery(rows, out / "gallery.png")
    write_atomically(out / "gallery.json", json.dumps(measures, indent=2) + "\n")
    for f in failures:
        print(f"khronos_gallery: check failed: {f}", file=sys.stderr)
    return 1 if (a.check and failures) else (2 if len(rows) == 0 else 0)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
