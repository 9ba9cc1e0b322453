#!/usr/bin/env python3
"""tools/lavapipe_jit.py compares JIT counts only with committed data of the same driver and CPU kind: another
kind's entry is skipped (said, passing), its own kind's is compared, --json replaces only its own kind's entry, and
/proc/cpuinfo's flags decide the kind. Exit 0 when every check holds, 1 otherwise."""
import contextlib
import io
import json
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
import lavapipe_jit as jit  # noqa: E402

AVX2 = {"isa": "AVX2", "vector_registers": 16, "model": "m"}
AVX512 = {"isa": "AVX-512", "vector_registers": 32, "model": "m", "registers_seen": 32}
COUNTS = {"total": 1000, "packed": 500, "scalar": 0, "divisions": 0, "blends": 100, "spills": 150}
failures = []


def check(what, ok):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    committed = tmp / "jit.json"
    jit.save_run(committed, {"driver": "d", "cpu": AVX2, "kernels": {"k": COUNTS}})
    fewer_spills = dict(COUNTS, spills=3)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        skipped = jit.moved({"k": fewer_spills}, committed, "d", AVX512)
    check("another CPU kind's counts are not compared", skipped == [])
    check("and the skip is said", "counts not compared" in out.getvalue() and "AVX-512" in out.getvalue())
    check("its own kind's moved counts fail", len(jit.moved({"k": fewer_spills}, committed, "d", AVX2)) == 1)
    check("its own kind's equal counts pass", jit.moved({"k": COUNTS}, committed, "d", AVX2) == [])
    check("another driver's counts are not compared", jit.moved({"k": fewer_spills}, committed, "other", AVX2) == [])
    jit.save_run(committed, {"driver": "d", "cpu": AVX512, "kernels": {"k": fewer_spills}})
    runs = jit.load_runs(committed)
    check("--json adds this kind beside the other", [r["cpu"]["isa"] for r in runs] == ["AVX2", "AVX-512"])
    jit.save_run(committed, {"driver": "d", "cpu": AVX512, "kernels": {"k": COUNTS}})
    runs = jit.load_runs(committed)
    check("--json replaces only its own kind", len(runs) == 2 and runs[0]["kernels"]["k"] == COUNTS
          and runs[1]["kernels"]["k"] == COUNTS and runs[0]["cpu"]["isa"] == "AVX2")
    table = jit.runs_markdown(runs, "jit")
    check("the table has one block per kind", table.count("| kernel |") == 2 and "**AVX-512**" in table)
    info = tmp / "cpuinfo"
    info.write_text("processor : 0\nmodel name : X\nflags : avx avx2 avx512f avx512vl\n")
    check("AVX-512F with VL is the AVX-512 kind", jit.cpu_kind(info)["vector_registers"] == 32)
    info.write_text("processor : 0\nmodel name : X\nflags : avx avx2 avx512f\n")
    check("AVX-512F without VL is AVX2 for llvmpipe", jit.cpu_kind(info)["isa"] == "AVX2")
    check("the ymm registers the code names are counted",
          jit.registers_seen(["  1:\tvaddps ymm17,ymm3,ymm2"]) == 18)

sys.exit(1 if failures else 0)
