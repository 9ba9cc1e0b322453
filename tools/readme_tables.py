#!/usr/bin/env python3
"""Writes the README's measured tables from committed data, so no published number is typed by hand.

Each table lives in a marked block of README.md:

    <!-- BEGIN generated:NAME (tools/readme_tables.py; do not edit) -->
    ...
    <!-- END generated:NAME -->

and is made from the files under report/data/ (what `fcomb analyze`, `fcomb conform` and `fcomb compare`
wrote, committed):

    paper-claims   analyze/analyze.json  (fcomb analyze)
    error-budget   analyze/analyze.json  (fcomb analyze, costs from the embedded bench.json)
    conformance    conform.json          (fcomb conform --validation --json)
    render-fig8    render/fig8/{teapot,robot}_metrics.json  (fcomb compare, tools/render_metrics.sh)
    render-beyond  render/beyond/teapot_metrics.json        (same)
    speed          ../report.json         (fcomb report: the benchmark joined with the conformance bands), and the
                   spread of each compute ratio over that run and the reruns in reruns/bench_*.json

Usage:
    readme_tables.py write [--readme README.md] [--data report/data]   rewrite every block in place
    readme_tables.py check [--readme README.md] [--data report/data]   exit 1 if a block differs from its data
    readme_tables.py compare KIND FRESH COMMITTED                      exit 1 if a fresh run moved a number
                                                                       beyond the tolerance stated below
        KIND: conform (two `fcomb conform --json` files) or render (two `<scene>_metrics.json` files)

Exit codes: 0 ok, 1 a check failed, 2 bad usage or bad input (one line on stderr). Only the standard library.
"""
import os
import re
import sys

from fcomb_tools import BadInput, load_json, sci, write_atomically

# How far a fresh run may move a number before `compare` fails. Conformance: GPU rounding on one driver is
# deterministic, but the grid's worst case may move with the driver's code generation; 10 % relative (and 1e-9
# absolute for values near 0) says "the same result" without demanding bit equality. Render metrics: the
# rasteriser is deterministic too; 2 % relative on max/mean abs and RMSE, 0.2 dB on PSNR.
CONFORM_REL_TOL = 0.10
CONFORM_ABS_TOL = 1e-9
RENDER_REL_TOL = 0.02
RENDER_PSNR_TOL_DB = 0.2





def fixed(x, decimals=4):
    return "—" if x is None else f"{x:.{decimals}f}"


def percent(x):
    return "—" if x is None else f"{100 * x:.2f} %"


# --- the blocks ----------------------------------------------------------------------------------------------------


def paper_claims(data):
    claims = load_json(os.path.join(data, "analyze", "analyze.json"))["paper_claims"]
    rows = ["| figure | claim | paper | fcomb, exact coefficients | paper closed forms | paper power-of-two fits | "
            "reproduced (within 10 %) |", "|---|---|---|---|---|---|---|"]
    for c in claims:
        fmt = percent if "relative" in c["claim"] or "share" in c["claim"] else fixed
        paper = fmt(c["paper"])
        cells = [fmt(c.get(k)) for k in ("measured_exact", "measured_paper_closed_form", "measured_paper_fit")]
        rows.append(f"| {c['figure']} | {c['claim']} | {paper} | {' | '.join(cells)} | "
                    f"{'yes' if c['reproduced'] else 'no'} |")
    return rows


def labels(data):
    # The catalogue's report labels, without the "(fcomb)" marker (the tables say which models are fcomb's).
    return {e["name"]: e["label"].replace(" (fcomb)", "") for e in load_json(os.path.join(data, "catalogue.json"))}


def error_budget(data):
    choices = load_json(os.path.join(data, "analyze", "analyze.json"))["error_budget"]
    label = labels(data)
    budgets = sorted({c["budget"] for c in choices}, reverse=True)
    ns = sorted({c["n"] for c in choices})
    pick = {(c["n"], c["budget"]): c for c in choices}

    def cell(n, b):
        c = pick[(n, b)]
        return f"{label.get(c['model'], c['model'])} ({c['cost']:.2f})"

    # Consecutive n with the same choices share a row.
    groups = []
    for n in ns:
        row = [cell(n, b) for b in budgets]
        if groups and groups[-1][1] == row:
            groups[-1][0].append(n)
        else:
            groups.append(([n], row))
    out = ["| n | " + " | ".join(f"E = {b:g}" for b in budgets) + " |", "|---" * (len(budgets) + 1) + "|"]
    for i, (group, row) in enumerate(groups):
        first, last = f"{group[0]:g}", f"{group[-1]:g}"
        if len(group) == 1:
            name = first
        elif i == len(groups) - 1:
            name = f"≥ {first}"
        elif len(group) == 2:
            name = f"{first}, {last}"
        else:
            name = f"{first} – {last}"
        out.append(f"| {name} | " + " | ".join(row) + " |")
    return out


def conformance(data):
    j = load_json(os.path.join(data, "conform.json"))
    validation = "on" if j.get("validation") else "off"
    out = [f"{j['device']}, {j['driver']}; validation {validation}, {j['validation_messages']} validation messages; "
           f"{j['inputs']} inputs × {j['shininess']} shininess values; overall: {'pass' if j['passed'] else 'FAIL'}.",
           "",
           "| variant | source | checked | max abs vs double formula | max error / tolerance | "
           "two acceptable values / GPU took the other | GPU max abs vs c^n (worst n band) | result |",
           "|---|---|---|---|---|---|---|---|"]
    for v in j["variants"]:
        relative = v.get("block") == "brdf"
        worst = v["max_rel_vs_reference"] if relative else v["max_abs_vs_reference"]
        worst_text = f"{sci(worst)} relative" if relative else sci(worst)
        bands = v.get("approximation_error") or []
        vs_lobe = sci(max(b["max_abs"] for b in bands)) if bands else "—"
        out.append(f"| {v['name']} | {v['source']} | {v['checked']} | {worst_text} | "
                   f"{v['max_tolerance_ratio']:.3g} | {v['either_side']} / {v['other_side']} | {vs_lobe} | "
                   f"{'pass' if v['passed'] else 'FAIL'} |")
    return out


def render_table(sets):
    out = ["| scene | model | n | max abs difference | mean abs | PSNR (dB) |", "|---|---|---|---|---|---|"]
    for path, scene, label in sets:
        for m in load_json(path)["models"]:
            if m["model"] == "blinn_phong":
                continue
            n = ", ".join(f"{x:g}" for x in sorted(m["n"])) if isinstance(m["n"], list) else f"{m['n']:g}"
            psnr = "∞" if m["psnr_db"] is None else f"{m['psnr_db']:.1f}"
            out.append(f"| {scene} | {label.get(m['model'], m['model'])} | {n} | {m['max_abs']:.3g} | "
                       f"{sci(m['mean_abs'])} | {psnr} |")
    return out


def render_fig8(data):
    label = labels(data)
    return render_table([(os.path.join(data, "render", "fig8", f"{s}_metrics.json"), s.capitalize(), label)
                         for s in ("teapot", "robot")])


def render_beyond(data):
    return render_table([(os.path.join(data, "render", "beyond", "teapot_metrics.json"), "Teapot", labels(data))])


def coherent_ratios(bench):
    """kernel name -> median time / pow of the coherent compute run of one `fcomb bench --json` file."""
    run = next((t for t in bench.get("throughput", []) if t.get("distribution") == "coherent"), None)
    if run is None:
        raise BadInput("a bench file has no coherent throughput run")
    return {k["name"]: k["ratio_to_pow"]["median"] for k in run["kernels"]}


def cpu_kind(bench):
    """(ISA, vector registers) of the CPU a bench file ran on (`host_cpu`); files from before CPU kinds were recorded
    are AVX2's (issue 24 established it by comparing them with an AVX-512 run)."""
    cpu = bench.get("host_cpu")
    return (cpu["isa"], cpu["vector_registers"]) if cpu else ("AVX2", 16)


def cpu_label(bench):
    cpu = bench.get("host_cpu")
    if not cpu:
        return "AVX2 (16 vector registers; the run predates the recording of CPU kinds, issue 24 established it)"
    return f"{cpu['isa']} ({cpu['vector_registers']} vector registers), {cpu['model']}"


def speed(data):
    report = load_json(os.path.join(os.path.dirname(data), "report.json"))
    label = labels(data)
    bench = load_json(os.path.join(data, "bench.json"))
    kind = cpu_kind(bench)
    # Every committed run of the same CPU kind with a coherent compute run: the report's, its reruns, and the
    # formulations run (which shares most rows).
    rerun_dir = os.path.join(data, "reruns")
    others = [os.path.join(rerun_dir, f) for f in sorted(os.listdir(rerun_dir)) if f.endswith(".json")] \
        if os.path.isdir(rerun_dir) else []
    formulations = os.path.join(data, "bench_formulations.json")
    if os.path.exists(formulations):
        others.append(formulations)
    runs = [coherent_ratios(bench)]
    for path in others:
        b = load_json(path)
        if cpu_kind(b) == kind:
            runs.append(coherent_ratios(b))

    def ratio(x):
        return "" if x is None else f"{x:.2f}"

    # The fragment columns with their IQR over the run's repetitions (the bench file's own stats).
    fragment = {(f.get("scene"), f.get("name")): f for f in bench.get("fragment", [])}

    def with_iqr(scene, name, key, median):
        stats = fragment.get((scene, name), {}).get(key)
        if median is None:
            return ""
        if not stats or "p25" not in stats:
            return ratio(median)
        return f"{median:.2f} [{stats['p25']:.2f}–{stats['p75']:.2f}]"

    def spread(name):
        values = [r[name] for r in runs if name in r]
        return f"{min(values):.2f}–{max(values):.2f} ({len(values)})" if len(values) > 1 else ""

    out = [f"| model | compute time / pow | range over the committed {kind[0]} runs (runs) | same, shuffled inputs | "
           "full-screen pass / pow [IQR] | Teapot render / pow [IQR] | Teapot, net of its no-specular floor [IQR] | "
           "max abs error, n in [32, 100) |",
           "|---|---|---|---|---|---|---|---|"]
    for m in report["models"]:
        band = next((b for b in m.get("bands") or [] if b["band"] == "[32, 100)"), None)
        error = sci(band["max_abs"]) if band else "—"
        out.append(f"| {label.get(m['name'], m['name'])} | {ratio(m.get('ratio_to_pow'))} | {spread(m['name'])} | "
                   f"{ratio(m.get('ratio_to_pow_divergent'))} | "
                   f"{with_iqr('fullscreen', m['name'], 'ratio_to_pow', m.get('fragment_fullscreen_ratio_to_pow'))} | "
                   f"{with_iqr('teapot', m['name'], 'ratio_to_pow', m.get('fragment_teapot_ratio_to_pow'))} | "
                   f"{with_iqr('teapot', m['name'], 'net_ratio_to_pow', m.get('fragment_teapot_net'))} | "
                   f"{error} |")
    out += ["", f"CPU: {cpu_label(bench)}; {bench.get('device')} ({bench.get('driver')})."]
    return out


BLOCKS = {
    "paper-claims": paper_claims,
    "error-budget": error_budget,
    "conformance": conformance,
    "render-fig8": render_fig8,
    "render-beyond": render_beyond,
    "speed": speed,
}

BLOCK_RE = re.compile(r"(<!-- BEGIN generated:([a-z0-9-]+)[^>]*-->\n)(.*?)(<!-- END generated:\2 -->)", re.S)


def regenerate(text, data):
    seen = []

    def replace(m):
        name = m.group(2)
        if name not in BLOCKS:
            raise BadInput(f"README block generated:{name} has no generator (known: {', '.join(BLOCKS)})")
        seen.append(name)
        return m.group(1) + "\n".join(BLOCKS[name](data)) + "\n" + m.group(4)

    new = BLOCK_RE.sub(replace, text)
    missing = [b for b in BLOCKS if b not in seen]
    if missing:
        raise BadInput(f"README has no block for {', '.join(missing)}")
    return new


# --- fresh run against committed data ------------------------------------------------------------------------------


def close(fresh, committed, rel, absolute=0.0):
    return abs(fresh - committed) <= max(rel * abs(committed), absolute)


def compare_conform(fresh, committed):
    failures = []
    f_by = {v["name"]: v for v in fresh["variants"]}
    committed_names = {v["name"] for v in committed["variants"]}
    failures += [f"{name}: not in the committed data (re-run it into report/data/conform.json)"
                 for name in f_by if name not in committed_names]
    if fresh.get("validation") != committed.get("validation"):
        failures.append(f"validation {fresh.get('validation')} (committed {committed.get('validation')})")
    for v in committed["variants"]:
        f = f_by.get(v["name"])
        if f is None:
            failures.append(f"{v['name']}: missing from the fresh run")
            continue
        if f["passed"] != v["passed"]:
            failures.append(f"{v['name']}: passed {f['passed']} (committed {v['passed']})")
        for key in ("max_abs_vs_reference", "max_rel_vs_reference", "max_tolerance_ratio"):
            if not close(f[key], v[key], CONFORM_REL_TOL, CONFORM_ABS_TOL):
                failures.append(f"{v['name']}: {key} {f[key]:.4g} (committed {v[key]:.4g}, "
                                f"tolerance {CONFORM_REL_TOL:.0%})")
    return failures


def compare_render(fresh, committed):
    failures = []
    f_by = {m["model"]: m for m in fresh["models"]}
    failures += [f"{name}: not in the committed data" for name in f_by
                 if name not in {m["model"] for m in committed["models"]}]
    for m in committed["models"]:
        f = f_by.get(m["model"])
        if f is None:
            failures.append(f"{m['model']}: missing from the fresh run")
            continue
        for key in ("max_abs", "mean_abs", "rmse"):
            if not close(f[key], m[key], RENDER_REL_TOL, 1e-9):
                failures.append(f"{m['model']}: {key} {f[key]:.4g} (committed {m[key]:.4g}, "
                                f"tolerance {RENDER_REL_TOL:.0%})")
        if (f["psnr_db"] is None) != (m["psnr_db"] is None) or (
                m["psnr_db"] is not None and abs(f["psnr_db"] - m["psnr_db"]) > RENDER_PSNR_TOL_DB):
            failures.append(f"{m['model']}: PSNR {f['psnr_db']} dB (committed {m['psnr_db']}, "
                            f"tolerance {RENDER_PSNR_TOL_DB} dB)")
    return failures


def main(argv):
    args = argv[1:]
    if not args or args[0] not in ("write", "check", "compare"):
        raise BadInput("usage: readme_tables.py write|check [--readme F] [--data D] | compare conform|render FRESH "
                       "COMMITTED")
    if args[0] == "compare":
        if len(args) != 4 or args[1] not in ("conform", "render"):
            raise BadInput("usage: readme_tables.py compare conform|render FRESH COMMITTED")
        fresh, committed = load_json(args[2]), load_json(args[3])
        try:
            failures = (compare_conform if args[1] == "conform" else compare_render)(fresh, committed)
        except (KeyError, TypeError) as e:
            raise BadInput(f"{args[2]} or {args[3]}: not a `fcomb {args[1]}` result ({e!r} missing or wrong)")
        for f in failures:
            print(f"moved: {f}", file=sys.stderr)
        print(f"{args[1]}: {len(failures)} number(s) moved beyond tolerance")
        return 1 if failures else 0
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    readme, data = os.path.join(root, "README.md"), os.path.join(root, "report", "data")
    rest = args[1:]
    while rest:
        if rest[0] in ("--readme", "--data") and len(rest) >= 2:
            if rest[0] == "--readme":
                readme = rest[1]
            else:
                data = rest[1]
            rest = rest[2:]
        else:
            raise BadInput(f"unknown argument {rest[0]}")
    try:
        with open(readme, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise BadInput(f"{readme}: {e.strerror}")
    try:
        new = regenerate(text, data)
    except (KeyError, TypeError) as e:
        raise BadInput(f"{data}: a data file lacks {e!r}")
    if args[0] == "check":
        if new != text:
            old_blocks = {m.group(2): m.group(3) for m in BLOCK_RE.finditer(text)}
            for m in BLOCK_RE.finditer(new):
                if old_blocks.get(m.group(2)) != m.group(3):
                    print(f"{readme}: block generated:{m.group(2)} differs from {data} "
                          f"(run tools/readme_tables.py write)", file=sys.stderr)
            return 1
        print(f"{readme}: {len(BLOCKS)} generated blocks match {data}")
        return 0
    if new != text:
        write_atomically(readme, new)
    print(f"{readme}: {len(BLOCKS)} generated blocks written from {data}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except BadInput as e:
        print(f"readme_tables.py: {e}", file=sys.stderr)
        sys.exit(2)
