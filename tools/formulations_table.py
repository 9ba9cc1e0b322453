#!/usr/bin/env python3
"""The formulation table of docs/lavapipe-costs.md, made from a committed `fcomb bench --json` file.

    formulations_table.py BENCH_JSON DOC          rewrite DOC's generated block from BENCH_JSON
    formulations_table.py BENCH_JSON DOC --check  exit 1 when DOC's block differs from what BENCH_JSON gives

The block sits between `<!-- BEGIN generated:formulations -->` and `<!-- END generated:formulations -->`.
Exit codes: 0 done / equal, 1 differs, 2 bad usage or input.
"""
import json
import sys

BEGIN = "<!-- BEGIN generated:formulations -->"
END = "<!-- END generated:formulations -->"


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


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--check"):
        fail("usage: formulations_table.py BENCH_JSON DOC [--check]")
    try:
        with open(argv[1]) as f:
            bench = json.load(f)
        with open(argv[2]) as f:
            doc = f.read()
        block = table(bench)
    except (OSError, ValueError, KeyError, TypeError, IndexError) as e:
        fail(f"{e.__class__.__name__}: {e}")
    if BEGIN not in doc or END not in doc:
        fail(f"{argv[2]} has no generated:formulations block")
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = f"{head}{BEGIN}\n{block}\n{END}{tail}"
    if len(argv) == 4:
        if new != doc:
            print(f"{argv[2]}: the formulations table differs from {argv[1]} (run tools/formulations_table.py)")
            return 1
        return 0
    with open(argv[2], "w") as f:
        f.write(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
