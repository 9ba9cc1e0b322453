#!/usr/bin/env python3
"""Tables made from a committed `fcomb bench --json` file: the formulation table of docs/lavapipe-costs.md and
the per-pixel cost table of docs/engine-integration.md.

    formulations_table.py BENCH_JSON DOC [--block B]          rewrite DOC's generated block B from BENCH_JSON
    formulations_table.py BENCH_JSON DOC [--block B] --check  exit 1 when DOC's block differs from BENCH_JSON's

B is `formulations` (default: the throughput runs, every kernel) or `per-pixel` (the per-pixel runs, 1 and 4
lights). The block sits between `<!-- BEGIN generated:B -->` and `<!-- END generated:B -->`.
Exit codes: 0 done / equal, 1 differs, 2 bad usage or input.
"""
import json
import sys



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
            cells.append(f"{r['median']:.2f} [{r['p25']:.2f}, {r['p75']:.2f}]")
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
            cells.append(f"{r['median']:.2f} [{r['p25']:.2f}, {r['p75']:.2f}]")
        lines.append(f"| `{name}` | {cells[0]} | {cells[1]} |")
    n = bench["per_pixel"][0]
    lines.append("")
    lines.append(
        f"{bench['device']}, {bench['driver']}; n ~ {n['shininess']:g} per pixel, {n['invocations']} invocations x "
        f"{n['pixels_per_invocation']} pixels, {n['repetitions']} repetitions, kernels interleaved, ratios against "
        "pow with the same number of lights within each repetition."
    )
    return "\n".join(lines)


def main(argv):
    args = argv[1:]
    check = "--check" in args
    args = [a for a in args if a != "--check"]
    block_name = "formulations"
    if "--block" in args:
        i = args.index("--block")
        if i + 1 >= len(args):
            fail("--block needs a name")
        block_name = args[i + 1]
        del args[i : i + 2]
    makers = {"formulations": table, "per-pixel": per_pixel_table}
    if len(args) != 2 or block_name not in makers:
        fail("usage: formulations_table.py BENCH_JSON DOC [--block formulations|per-pixel] [--check]")
    bench_path, doc_path = args
    begin, end = f"<!-- BEGIN generated:{block_name} -->", f"<!-- END generated:{block_name} -->"
    try:
        with open(bench_path) as f:
            bench = json.load(f)
        with open(doc_path) as f:
            doc = f.read()
        block = makers[block_name](bench)
    except (OSError, ValueError, KeyError, TypeError, IndexError) as e:
        fail(f"{e.__class__.__name__}: {e}")
    if begin not in doc or end not in doc:
        fail(f"{doc_path} has no generated:{block_name} block")
    head, rest = doc.split(begin, 1)
    _, tail = rest.split(end, 1)
    new = f"{head}{begin}\n{block}\n{end}{tail}"
    if check:
        if new != doc:
            print(f"{doc_path}: the {block_name} table differs from {bench_path} (run tools/formulations_table.py)")
            return 1
        return 0
    with open(doc_path, "w") as f:
        f.write(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
