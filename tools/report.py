#!/usr/bin/env python3
"""Write fcomb's speed-against-error report from `fcomb analyze`, `fcomb conform` and `fcomb bench` output.

Usage:
    report.py REPORT_DIR

REPORT_DIR/data/ must hold catalogue.json, conform.json and bench.json (and analyze/analyze.json). Writes REPORT_DIR/README.md (the
report page), REPORT_DIR/report.json (the joined table), pareto_<band>.png per n band and scaling_compute.png
(scaling_render.png too when the benchmark has render timings). Each file goes to a temporary name first and is
renamed into place. Exit status: 0 success, 2 bad usage or bad input.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

from fcomb_tools import BadInput, atomic_path, breakdown_shares, load_json, write_atomically

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PROG = "report"
# Filled from REPORT_DIR/data/catalogue.json (written by `fcomb report` from fcomb's model catalogue,
# host/models/catalogue.hpp): each benchmark kernel's label, the function whose error a formulation shares, and
# which kernels are physically based BRDFs (benchmarked beside the lobes but not approximations of cos^n: no
# conformance error, a cost row of their own).
NET_FLOOR_LIMIT = 0.95  # the no-specular floor's p75 / pow below which net fragment ratios are reported
SAME_FUNCTION: dict = {}
LABEL: dict = {}
PHYSICALLY_BASED: tuple = ()
BLOCK_IN_SHADER: tuple = ()  # rows whose compute cost is the lobe alone (block from a uniform n): off the fronts


def read_catalogue(path: str) -> None:
    global SAME_FUNCTION, LABEL, PHYSICALLY_BASED, BLOCK_IN_SHADER
    rows = load(path)
    try:
        LABEL = {r["name"]: r["label"] for r in rows}
        SAME_FUNCTION = {r["name"]: r["same_function_as"] for r in rows if r["same_function_as"]}
        PHYSICALLY_BASED = tuple(r["name"] for r in rows if r["physically_based"])
        BLOCK_IN_SHADER = tuple(r["name"] for r in rows if r.get("block_in_shader"))
    except (TypeError, KeyError) as e:
        raise InputError(f"{path}: not fcomb's catalogue ({e})")


InputError = BadInput  # a bad input or usage: one line, exit 2 (fcomb_tools)
load = load_json


def pareto_front(points):
    """Names of the points no other point beats on both cost and error."""
    front = []
    for name, cost, err in points:
        dominated = any(c <= cost and e <= err and (c < cost or e < err) for n2, c, e in points if n2 != name)
        if not dominated:
            front.append(name)
    return front


def join(conform, bench):
    errors = {v["name"]: v for v in conform.get("variants", [])}
    throughput = {t["distribution"]: t for t in bench.get("throughput", [])}
    if "coherent" not in throughput:
        raise InputError("bench.json has no coherent-input throughput run")
    divergent = throughput.get("divergent", {"kernels": []})
    div_ratio = {k["name"]: k["ratio_to_pow"]["median"] for k in divergent["kernels"]}
    fragment = {(k["scene"], k["name"]): k for k in bench.get("fragment", [])}

    def net(scene, name):
        # (time - floor) / (pow - floor) means something only where the floor is clearly below pow: where the
        # no-specular pass's upper quartile reaches 0.95 of pow, the difference is within the run's noise.
        floor = fragment.get((scene, "no_specular"), {}).get("ratio_to_pow", {})
        if floor.get("p75", 1.0) >= NET_FLOOR_LIMIT:
            return None
        return fragment.get((scene, name), {}).get("net_ratio_to_pow", {}).get("median")

    rows = []
    for k in throughput["coherent"]["kernels"]:
        name = k["name"]
        if name == "empty" or name in PHYSICALLY_BASED:
            # The BRDFs have conformance variants of their own now, but no error vs cos^n: not lobe rows.
            continue
        err = errors.get(SAME_FUNCTION.get(name, name))
        if err is None:
            continue
        rows.append({
            "name": name,
            "ratio_to_pow": k["ratio_to_pow"]["median"],
            "ratio_iqr": [k["ratio_to_pow"]["p25"], k["ratio_to_pow"]["p75"]],
            "ratio_to_pow_divergent": div_ratio.get(name),
            "fragment_fullscreen_ratio_to_pow": fragment.get(("fullscreen", name), {}).get("ratio_to_pow", {}).get("median"),
            "fragment_teapot_ratio_to_pow": fragment.get(("teapot", name), {}).get("ratio_to_pow", {}).get("median"),
            "fragment_fullscreen_net": net("fullscreen", name),
            "fragment_teapot_net": net("teapot", name),
            "evaluations_per_second": k["evaluations_per_second"],
            "conformance": "pass" if err.get("passed") else "FAIL",
            "max_abs_vs_formula": err.get("max_abs_vs_reference"),
            "bands": err.get("approximation_error", []),
        })
    if not rows:
        raise InputError("no benchmark kernel matches a conformance variant")
    return rows


def fmt(v, spec="{:.3f}"):
    return "n/a" if v is None else spec.format(v)


def band_names(rows):
    names = []
    for r in rows:
        for b in r["bands"]:
            if b["band"] not in names:
                names.append(b["band"])
    return names


def band_error(row, band):
    for b in row["bands"]:
        if b["band"] == band:
            return b
    return None


def plot_pareto(rows, band, path):
    # Formulations of one function share its error: plot only the fastest of them (the table lists all).
    best = {}
    for r in rows:
        if r["name"] in BLOCK_IN_SHADER:
            continue  # their compute row times the lobe without the block it needs per pixel
        key = SAME_FUNCTION.get(r["name"], r["name"])
        if key not in best or r["ratio_to_pow"] < best[key]["ratio_to_pow"]:
            best[key] = r
    pts = []
    for r in best.values():
        b = band_error(r, band)
        if b is not None:
            pts.append((r["name"], r["ratio_to_pow"], max(b["max_abs"], 1e-7)))
    front = set(pareto_front(pts))
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for i, (name, cost, err) in enumerate(sorted(pts, key=lambda p: (p[2], p[1]))):
        on = name in front
        ax.scatter(cost, err, s=70 if on else 35, color="tab:red" if on else "tab:gray", zorder=3,
                   edgecolor="black" if on else "none")
        # Alternate label sides so models with nearly equal error stay readable.
        ax.annotate(LABEL.get(name, name), (cost, err), textcoords="offset points",
                    xytext=(6, 4) if i % 2 == 0 else (6, -10), fontsize=8)
    fr = sorted((p for p in pts if p[0] in front), key=lambda p: p[1])
    ax.plot([p[1] for p in fr], [p[2] for p in fr], color="tab:red", lw=1, ls="--", label="Pareto front")
    ax.set_yscale("log")
    ax.set_xscale("log")
    ax.set_xlabel("compute time relative to exact pow (median, same run; log)")
    ax.set_ylabel("max |F - cos^n| on the GPU (log)")
    ax.set_title(f"Speed against error, n in {band}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper right")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=150, format="png")
    plt.close(fig)
    return sorted(front)


def plot_scaling(points, xkey, xlabel, title, path):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    by = {}
    for p in points:
        by.setdefault(p["kernel"], []).append(p)
    for name, ps in by.items():
        ps.sort(key=lambda p: p[xkey])
        ax.plot([p[xkey] for p in ps], [p["time_ns"]["median"] * 1e-6 for p in ps], marker="o", label=LABEL.get(name, name))
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("median time (ms, log)")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=150, format="png")
    plt.close(fig)


def floor_sentence(bench):
    """The no-specular floor of each fragment scene as a share of pow's time, from bench.json's fragment rows."""
    parts = []
    for k in bench.get("fragment", []):
        if k.get("name") == "no_specular":
            r = k.get("ratio_to_pow", {})
            parts.append(f"{r.get('median', float('nan')):.2f}x pow's time in the {k.get('scene')} scene "
                         f"(IQR {r.get('p25', float('nan')):.2f}-{r.get('p75', float('nan')):.2f})")
    if not parts:
        return "not in this bench.json (an older run)."
    pow_ms = {k["scene"]: (k["time_ns"]["median"] * 1e-6, k.get("width"), k.get("height"))
              for k in bench.get("fragment", []) if k.get("name") == "blinn_phong"}
    size = ""
    if "fullscreen" in pow_ms and "teapot" in pow_ms and pow_ms["fullscreen"][1:] == pow_ms["teapot"][1:]:
        (f, w, h), (t, _, _) = pow_ms["fullscreen"], pow_ms["teapot"]
        size = (f" With pow, the full-screen pass shades every one of its {w}x{h} pixels in {f:.1f} ms and the Teapot "
                f"takes {t:.1f} ms at the same size while covering only part of the frame.")
    return "; ".join(parts) + "." + size + " " + breakdown_sentence(bench)


def breakdown_sentence(bench):
    """What each fragment pass is made of, from bench.json's fragment_breakdown rows (fcomb bench, since issue 14
    item 3): the shares of pow's pass as differences of the parts' median ratios."""
    rows = {(r["scene"], r["part"]): r["ratio_to_pow"]["median"] for r in bench.get("fragment_breakdown", [])}
    shares = breakdown_shares(bench)
    if not shares:
        return ("This bench.json has no fragment breakdown (an older `fcomb bench`); docs/lavapipe-costs.md, Finding 5, "
                "takes lavapipe's passes apart.")
    out = []
    for s, r in shares.items():
        text = (f"in the {s} scene, clearing and storing the targets with no draws takes {r['clear']:.2f} of pow's pass, "
                f"the draws with a constant-colour fragment add {r['geometry']:.2f}, the shading without the "
                f"lobe {r['shading']:.2f} and pow's lobe {r['lobe']:.2f}")
        extra = [f"{label}: {rows[(s, p)]:.2f}" for p, label in (("pow_rgba16f", "pow's pass into an RGBA16F target"),
                                                                  ("pow_msaa4", "with 4x MSAA"),
                                                                  ("readback_copy", "the read-back copy after it"))
                 if (s, p) in rows]
        if extra:
            text += " (" + "; ".join(extra) + ")"
        out.append(text)
    return ("What the passes are made of (`fcomb bench`'s fragment breakdown, differences of median ratios to pow's "
            "pass in the same repetitions): " + "; ".join(out) + ".")


def cpu_label(bench):
    """The CPU kind of a bench file (`host_cpu`); files from before CPU kinds were recorded are AVX2's (issue 24)."""
    cpu = bench.get("host_cpu")
    if not cpu:
        return "AVX2 (16 vector registers; recorded before CPU kinds were, issue 24 established it)"
    return f"{cpu['isa']} ({cpu['vector_registers']} vector registers), {cpu['model']}"


def markdown(rows, fronts, conform, bench, analyze):
    t = bench["throughput"][0]
    lines = [
        "# fcomb: speed against error",
        "",
        f"Device: **{bench.get('device')}** ({bench.get('driver')}); CPU: **{cpu_label(bench)}** (lavapipe's code and "
        "timings belong to the CPU kind it JITs for). Generated by `fcomb report` from "
        "`data/bench.json`, `data/conform.json` and `data/analyze/`.",
        "",
        "## How it was measured",
        "",
        f"- Compute cost: an ALU-bound kernel, {t['invocations']} invocations x {t['iterations']} evaluations, four "
        "independent chains per invocation, inputs from a buffer drifting by a runtime step (nothing folds), one "
        f"result written per invocation; timestamp queries around each dispatch; all kernels interleaved in one "
        f"command buffer per repetition, order rotated; {t['warmup']} warm-up + {t['repetitions']} timed "
        "repetitions. Ratios to pow are taken within each repetition, then the median. n = "
        f"{t['shininess']:g}; inputs cover u in [0, 1.25 u_tail] (the whole highlight and some of the zero tail).",
        "- *coherent*: neighbouring invocations get neighbouring u (like pixels); *divergent*: the same inputs shuffled.",
        "- Fragment cost: the project's renderer, one sample per pixel, GPU time by timestamp queries around the render "
        "pass, models interleaved per repetition: a full-screen pass (the camera inside a sphere's silhouette, so every "
        "pixel is shaded once, like a G-buffer lighting pass) and the Teapot. Each scene is also drawn with no specular "
        "lobe at all (the same pipelines with a model id the shader does not know, so the lobe and the half vector "
        "compile away): that floor is "
        + floor_sentence(bench) + " The *net* columns are (time - floor) / (pow - floor), per repetition: the lobe's "
        f"cost in the frame against pow's; n/a where the floor's upper quartile reaches {NET_FLOOR_LIMIT} of pow's "
        "time (the lobe's share is then within the run's noise).",
        "- Error: from `fcomb conform`, on the values the GPU returned, against exact cos^n in double; max abs, max "
        "relative in the epicenter (gamma <= connect(n)), RMS over the conformance grid's lobe samples.",
        "",
        "## Headline (coherent inputs, n = 80 for cost; error over n in [32, 100))",
        "",
        "| model | compute time / pow | full-screen pass / pow | net | Teapot render / pow | net | max abs error | "
        "epicenter max rel | conformance |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        b = band_error(r, "[32, 100)")
        lines.append(f"| {LABEL.get(r['name'], r['name'])} | {r['ratio_to_pow']:.3f} | "
                     f"{fmt(r['fragment_fullscreen_ratio_to_pow'])} | {fmt(r['fragment_fullscreen_net'], '{:.2f}')} | "
                     f"{fmt(r['fragment_teapot_ratio_to_pow'])} | {fmt(r['fragment_teapot_net'], '{:.2f}')} | "
                     f"{fmt(b and b['max_abs'], '{:.3g}')} | {fmt(b and 100 * b['max_rel_epicenter'], '{:.2f} %')} | "
                     f"{r['conformance']} |")
    lines += ["", "## Cost against error per n band", ""]
    for band in band_names(rows):
        lines += [f"### n in {band}", "", f"![Pareto plot](pareto_{band_file(band)}.png)", "",
                  "Pareto front: " + ", ".join(LABEL.get(n, n) for n in fronts[band])
                  + " (rows with the block computed in the shader are off the plot: their compute cost is the lobe "
                  "alone; the per-pixel table in `data/bench.log` has block and lobe)", "",
                  "| model | time / pow (coherent) | IQR | divergent | max abs | epicenter max rel | RMS |",
                  "|---|---|---|---|---|---|---|"]
        for r in rows:
            b = band_error(r, band)
            if b is None:
                continue
            lines.append(f"| {LABEL.get(r['name'], r['name'])} | {r['ratio_to_pow']:.3f} | "
                         f"{r['ratio_iqr'][0]:.3f}-{r['ratio_iqr'][1]:.3f} | {fmt(r['ratio_to_pow_divergent'])} | "
                         f"{b['max_abs']:.4g} | {100 * b['max_rel_epicenter']:.2f} % | {b['rms']:.4g} |")
        lines.append("")
    pbr = [k for k in t["kernels"] if k["name"] in PHYSICALLY_BASED]
    if pbr:
        lines += ["## The paper's physically based survey models (cost only)", "",
                  "Cook-Torrance and Löw's ABC are whole BRDFs of four cosines, not approximations of cos^n, so they have "
                  "no error against it and stay off the Pareto plots. Their kernels take N.H = c and N.L, N.V, V.H as c "
                  "times runtime factors (0.97, 0.95, 0.99; three multiplies, included), with parameters from fcomb's "
                  "shininess mapping at this n (README \"Beyond the paper\"). The lobe rows above cost one cosine; "
                  "a real shader pays about three dot products more for these.", "",
                  "| model | time / pow (coherent) | IQR |", "|---|---|---|"]
        for k in pbr:
            q = k["ratio_to_pow"]
            lines.append(f"| {LABEL.get(k['name'], k['name'])} | {q['median']:.3f} | {q['p25']:.3f}-{q['p75']:.3f} |")
        lines.append("")
    lines += ["## Scaling", "", "![compute scaling](scaling_compute.png)", ""]
    if bench.get("render_scaling"):
        lines += ["![render scaling](scaling_render.png)", ""]
    if bench.get("op_counts"):
        lines += ["## Instructions per evaluation (optimised SPIR-V)", "",
                  "| model | add/mul | fma | div | min/max/clamp | transcendental | compare | select | branch | total |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for name, c in bench["op_counts"].items():
            lines.append(f"| {LABEL.get(name, name)} | {c['add_mul']} | {c['fma']} | {c['div']} | {c['min_max_clamp']} | "
                         f"{c['transcendental']} | {c['compare']} | {c['select']} | {c['branch']} | {c['total']} |")
        lines.append("")
    if analyze:
        lines += ["## The paper's claims", "", "| figure | claim | paper | fcomb (exact) | paper fits | reproduced |",
                  "|---|---|---|---|---|---|"]
        for c in analyze.get("paper_claims", []):
            lines.append(f"| {c['figure']} | {c['claim']} | {c['paper']:.4g} | {fmt(c['measured_exact'], '{:.4g}')} | "
                         f"{fmt(c['measured_paper_fit'], '{:.4g}')} | {'yes' if c['reproduced'] else 'no'} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def band_file(band: str) -> str:
    return band.strip("[]()").replace(", ", "-")


def main(argv) -> int:
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.splitlines()[0])
    ap.add_argument("report_dir")
    args = ap.parse_args(argv)
    data = os.path.join(args.report_dir, "data")
    try:
        read_catalogue(os.path.join(data, "catalogue.json"))
        conform = load(os.path.join(data, "conform.json"))
        bench = load(os.path.join(data, "bench.json"))
        analyze_path = os.path.join(data, "analyze", "analyze.json")
        analyze = load(analyze_path) if os.path.exists(analyze_path) else None
        rows = join(conform, bench)
    except (KeyError, TypeError, ValueError, AttributeError) as e:
        # A file of the right JSON but the wrong shape: one line, exit 2, never a traceback.
        print(f"{PROG}: error: the inputs are not fcomb conform/bench/analyze output ({type(e).__name__}: {e})",
              file=sys.stderr)
        return 2
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    fronts = {}
    for band in band_names(rows):
        fronts[band] = plot_pareto(rows, band, os.path.join(args.report_dir, f"pareto_{band_file(band)}.png"))
    if bench.get("scaling"):
        plot_scaling(bench["scaling"], "evaluations", "evaluations per dispatch", "Compute time against work",
                     os.path.join(args.report_dir, "scaling_compute.png"))
    if bench.get("render_scaling"):
        plot_scaling(bench["render_scaling"], "pixels", "pixels", "Render time against resolution",
                     os.path.join(args.report_dir, "scaling_render.png"))
    joined = {"device": bench.get("device"), "driver": bench.get("driver"), "cpu": cpu_label(bench), "models": rows,
              "pareto_fronts": fronts}
    write_atomically(os.path.join(args.report_dir, "report.json"), json.dumps(joined, indent=1) + "\n")
    write_atomically(os.path.join(args.report_dir, "README.md"), markdown(rows, fronts, conform, bench, analyze))
    print(f"{PROG}: wrote {args.report_dir}/README.md, report.json and {len(fronts)} Pareto plots")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
