#!/usr/bin/env python3
"""Tables made from a committed `fcomb bench --json` file: the formulation and fragment-breakdown tables of
docs/lavapipe-costs.md and the per-pixel cost table of docs/engine-integration.md.

    formulations_table.py BENCH_JSON DOC [--block B]          rewrite DOC's generated block B from BENCH_JSON
    formulations_table.py BENCH_JSON DOC [--block B] --check  exit 1 when DOC's block differs from BENCH_JSON's
    --rerun BENCH_JSON2 (fragment-breakdown only): a column with a second run's medians

B is `formulations` (default: the throughput runs, every kernel), `per-pixel` (the per-pixel runs, 1 and 4
lights) or `fragment-breakdown` (what a fragment pass's time is made of, both scenes). The block sits between `<!-- BEGIN generated:B -->` and `<!-- END generated:B -->`.
Exit codes: 0 done / equal, 1 differs, 2 bad usage or input.
"""
import sys

from fcomb_tools import BadInput, breakdown_shares, load_json, median_iqr, update_block


def fail(msg):
    print(f"formulations_table: error: {msg}", file=sys.stderr)
    sys.exit(2)


def table(bench):
    runs = {t["distribution"]: {k["name"]: k for k in t["kernels"]} for t in bench["throughput"]}
    if set(runs) != {"coherent", "divergent"}:
        fail("the bench file needs one coherent and one divergent throughput run")
    names = [k["name"] for k in bench["throughput"][0]["kernels"] if k["name"] not in ("blinn_phong", "empty")]
    lines = [
        "| kernel | what it computes | coherent: time / pow, median [IQR] | divergent: time / pow, median [IQR] |",
        "|---|---|---|---|",
    ]
    for name in names:
        cells = []
        for d in ("coherent", "divergent"):
            r = runs[d][name]["ratio_to_pow"]
            cells.append(median_iqr(r))
        note = runs["coherent"][name]["note"] or "the library's form"
        lines.append(f"| `{name}` | {note} | {cells[0]} | {cells[1]} |")
    n = bench["throughput"][0]
    lines.append("")
    lines.append(
        f"{bench['device']}, {bench['driver']}; n = {n['shininess']:g}, {n['invocations']} invocations x "
        f"{n['iterations']} evaluations, {n['repetitions']} repetitions, kernels interleaved, ratios within each "
        "repetition."
    )
    return "\n".join(lines)


def per_pixel_table(bench):
    runs = {t["lights"]: {k["name"]: k for k in t["kernels"]} for t in bench.get("per_pixel", [])}
    if set(runs) != {1, 4}:
        fail("the bench file needs per-pixel runs with 1 and 4 lights")
    names = [k["name"] for k in bench["per_pixel"][0]["kernels"] if k["name"] != "empty"]
    lines = [
        "| kernel | 1 light: time / pow, median [IQR] | 4 lights: time / pow, median [IQR] |",
        "|---|---|---|",
    ]
    for name in names:
        cells = []
        for lights in (1, 4):
            r = runs[lights][name]["ratio_to_pow"]
            cells.append(median_iqr(r))
        lines.append(f"| `{name}` | {cells[0]} | {cells[1]} |")
    n = bench["per_pixel"][0]
    lines.append("")
    lines.append(
        f"{bench['device']}, {bench['driver']}; n ~ {n['shininess']:g} per pixel, {n['invocations']} invocations x "
        f"{n['pixels_per_invocation']} pixels, {n['repetitions']} repetitions, kernels interleaved, ratios against "
        "pow with the same number of lights within each repetition."
    )
    return "\n".join(lines)


BREAKDOWN_PARTS = [
    ("clear", "render pass with no draws: clear and store of the RGBA32F + depth targets"),
    ("flat", "every draw, fragment writes the base colour: vertex stage, rasterisation, depth, colour writes"),
    ("no_specular", "full shading without the lobe (the net columns' floor)"),
    ("pow", "full shading with pow: the reference pass"),
    ("pow_rgba16f", "the same pass into an RGBA16F target"),
    ("pow_msaa4", "the same pass with 4 samples per pixel and the resolve"),
    ("readback_copy", "copy of pow's result image into the host-visible buffer (GPU timestamps)"),
    ("host_read", "the host's read of that buffer into floats (CPU wall clock)"),
]


def breakdown_rows(bench):
    rows = {(r["scene"], r["part"]): r for r in bench.get("fragment_breakdown", [])}
    if not all((s, p) in rows for s in ("fullscreen", "teapot") for p, _ in BREAKDOWN_PARTS):
        fail("the bench file needs fragment_breakdown rows for both scenes (fcomb bench with fragment measurements)")
    return rows


def breakdown_table(bench, rerun=None):
    rows = breakdown_rows(bench)
    again = breakdown_rows(rerun) if rerun is not None else None
    scenes = ["fullscreen", "teapot"]
    head = "| part | what it times |"
    for s in ("full screen", "Teapot"):
        head += f" {s}: ms | {s}: / pow's pass, median [IQR] |" + (f" {s}: rerun |" if again else "")
    lines = [head, "|---|---|" + "---|" * (len(scenes) * (3 if again else 2))]
    for part, what in BREAKDOWN_PARTS:
        cells = []
        for s in scenes:
            r = rows[(s, part)]
            q = r["ratio_to_pow"]
            cells += [f"{r['ms']['median']:.2f}", median_iqr(q)]
            if again:
                cells.append(f"{again[(s, part)]['ratio_to_pow']['median']:.2f}")
        lines.append(f"| `{part}` | {what} | " + " | ".join(cells) + " |")
    shares = breakdown_shares(bench)
    lines.append("")
    lines.append("Shares of pow's pass, as differences of the medians above (full screen / Teapot): " + "; ".join(
        f"{label} {shares['fullscreen'][key]:.2f} / {shares['teapot'][key]:.2f}"
        for label, key in [("clear", "clear"), ("geometry, rasterisation and writes", "geometry"),
                           ("shading without the lobe", "shading"), ("the lobe", "lobe")]
    ) + ".")
    w = rows[("fullscreen", "pow")]
    reps = w["ms"]["count"]
    lines.append("")
    lines.append(
        f"{bench['device']}, {bench['driver']}; {w['width']}x{w['height']}, n = {bench['throughput'][0]['shininess']:g}, one sample per pixel unless "
        f"named, {reps} repetitions, the passes interleaved, ratios within each repetition"
        + ("; the rerun column is a second run's median." if again else ".")
    )
    return "\n".join(lines)


def main(argv):
    args = argv[1:]
    check = "--check" in args
    args = [a for a in args if a != "--check"]

    def option(flag, default):
        if flag not in args:
            return default
        i = args.index(flag)
        if i + 1 >= len(args):
            fail(f"{flag} needs a value")
        value = args[i + 1]
        del args[i : i + 2]
        return value

    block_name = option("--block", "formulations")
    rerun_path = option("--rerun", None)
    makers = {"formulations": table, "per-pixel": per_pixel_table, "fragment-breakdown": breakdown_table}
    if len(args) != 2 or block_name not in makers:
        fail("usage: formulations_table.py BENCH_JSON DOC [--block formulations|per-pixel|fragment-breakdown] "
             "[--check]")
    bench_path, doc_path = args
    try:
        bench = load_json(bench_path)
        if rerun_path is not None:
            if block_name != "fragment-breakdown":
                fail("--rerun is for the fragment-breakdown block")
            block = breakdown_table(bench, load_json(rerun_path))
        else:
            block = makers[block_name](bench)
        same = update_block(doc_path, block_name, block, check)
    except BadInput as e:
        fail(str(e))
    except (ValueError, KeyError, TypeError, IndexError) as e:
        fail(f"{e.__class__.__name__}: {e}")
    if not same:
        print(f"{doc_path}: the {block_name} table differs from {bench_path} (run tools/formulations_table.py)")
        return 1
    return 0

if __name__ == "__main__":
    sys.exit(main(sys.argv))
