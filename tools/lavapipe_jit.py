#!/usr/bin/env python3
"""Read the x86 code that lavapipe's LLVM JIT made for a benchmark kernel, and summarise it.

Mesa's release builds print no NIR or LLVM IR (NIR_DEBUG and GALLIVM_DEBUG exist only in debug builds), but
llvmpipe keeps every compiled shader in its disk cache as the ELF object LLVM emitted (zstd-compressed after a
small header). This tool runs `fcomb-core bench --quick` once with only the always-run kernels and once per
requested kernel, each into its own fresh cache (MESA_SHADER_CACHE_DIR), takes the objects the second run added,
disassembles them with objdump and counts what matters for cost on an 8-lane AVX2 target:

  packed    8-lane float ops (v...ps)            scalar    one-lane float arithmetic (vaddss, vdivss, ...)
  divisions vdivps (+ vdivss)                    blends    vblendvps (selects, and llvmpipe's execution masks)
  spills    ymm moves to or from the stack       total     every instruction in the object

Usage:
  lavapipe_jit.py summary FCOMB_CORE --kernel NAME [--kernel NAME ...] [--asm-dir DIR] [--json FILE]
  lavapipe_jit.py check FCOMB_CORE --kernel NAME [...] --max-scalar N [--against JSON]
      exit 1 when a kernel has more than N scalar float arithmetic instructions: the benchmark's arithmetic has
      been moved into llvmpipe's per-lane store loop (shaders/bench/keep_vector.glsl says why), so its timing
      would measure the store; with --against, also when a count moved more than 10 % from a committed summary
      made by the same driver (the counts are deterministic for one Mesa and LLVM).
  lavapipe_jit.py fragment FCOMB --scene GLTF --model NAME [--model NAME ...] [--asm-dir DIR] [--json FILE]
                  [--against JSON]
      the same counts for the renderer's fragment shader: `fcomb render GLTF --model NAME --samples 1` (64x64)
      into a fresh cache per model; the objects every model's cache shares (the vertex shader) are dropped, what
      is left is that model's fragment shader (the lobe inside the light loop, with the material read and the
      rest of the shading). With --against, exit 1 when a count moved more than 10 % from a committed summary
      made by the same driver.
  lavapipe_jit.py table JSON DOC [--block NAME] [--check]
      write (or check) DOC's block between <!-- BEGIN generated:NAME --> and <!-- END generated:NAME -->
      (NAME: jit, the default, or jit-fragment).
Exit codes: 0 success, 1 a check failed, 2 bad usage or input (no zstd/objdump, the run failed), 77 skipped (the
device is not llvmpipe, or its cache holds no ELF objects: another Mesa's cache format).
"""
import argparse
import collections
import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

ZSTD_MAGIC = b"\x28\xb5\x2f\xfd"
SCALAR_ARITH = re.compile(r"^v(add|sub|mul|div|sqrt|min|max|fmadd\w*|fmsub\w*|fnmadd\w*)ss$")
SKIP = 77


class Refused(Exception):
    """A bad input or an environment the tool cannot work in (exit 2)."""


class Skipped(Exception):
    """Not lavapipe or not its cache format (exit 77)."""


def run_bench(fcomb, kernels, cache_dir):
    env = dict(os.environ, MESA_SHADER_CACHE_DIR=str(cache_dir))
    env.pop("MESA_SHADER_CACHE_DISABLE", None)
    env.pop("MESA_DISK_CACHE_SINGLE_FILE", None)
    args = [fcomb, "bench", "--quick", "--no-scaling", "--no-fragment", "--distribution", "coherent"]
    for k in kernels:
        args += ["--kernel", k]
    r = subprocess.run(args, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise Refused(f"{' '.join(args)} failed ({r.returncode}): {r.stderr.strip().splitlines()[-1:]}")
    if "llvmpipe" not in r.stdout:
        raise Skipped("the device is not llvmpipe; its JIT code is not in Mesa's disk cache")
    device = next((line for line in r.stdout.splitlines() if line.startswith("device: ")), "device: unknown")
    return device[len("device: "):]


def code_key(obj):
    """A key for an object's code: its instructions with addresses and 0x constants masked. The objects' bytes
    differ between runs of the same shader (llvmpipe bakes run-time pointers into them), their code does not."""
    text = "\n".join(re.sub(r"0x[0-9a-f]+", "#", line.split("\t", 1)[1]) for line in disassemble(obj))
    return hashlib.sha256(text.encode()).hexdigest()


def cached_objects(cache_dir):
    """The ELF objects in a Mesa disk cache, keyed by code_key."""
    objects = {}
    for path in pathlib.Path(cache_dir).rglob("*"):
        if not path.is_file():
            continue
        data = path.read_bytes()
        at = data.find(ZSTD_MAGIC)
        if at < 0:
            continue
        out = subprocess.run(["zstd", "-d", "-q", "-c"], input=data[at:], capture_output=True)
        if out.returncode == 0 and out.stdout[:4] == b"\x7fELF":
            objects[code_key(out.stdout)] = out.stdout
    return objects


def disassemble(obj):
    with tempfile.NamedTemporaryFile(suffix=".o") as f:
        f.write(obj)
        f.flush()
        r = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-M", "intel", f.name], capture_output=True,
                           text=True)
    if r.returncode != 0:
        raise Refused(f"objdump failed: {r.stderr.strip()}")
    return [line for line in r.stdout.splitlines() if re.match(r"^\s+[0-9a-f]+:\t", line)]


def summarise(lines):
    ops = collections.Counter(line.split("\t")[1].split()[0] for line in lines if len(line.split("\t")) > 1)
    spills = sum(1 for line in lines if re.search(r"\tvmov(aps|dqa|ups)\s+(ymm\d+,YMMWORD PTR \[rsp|YMMWORD PTR "
                                                     r"\[rsp[^\]]*\],ymm)", line))
    return {
        "total": sum(ops.values()),
        "packed": sum(v for k, v in ops.items() if k.startswith("v") and k.endswith("ps")),
        "scalar": sum(v for k, v in ops.items() if SCALAR_ARITH.match(k)),
        "divisions": ops["vdivps"] + ops["vdivss"],
        "blends": ops["vblendvps"],
        "spills": spills,
    }


def run_render(fcomb, scene, model, cache_dir):
    env = dict(os.environ, MESA_SHADER_CACHE_DIR=str(cache_dir))
    env.pop("MESA_SHADER_CACHE_DISABLE", None)
    env.pop("MESA_DISK_CACHE_SINGLE_FILE", None)
    out = pathlib.Path(cache_dir) / "render.png"
    args = [fcomb, "render", scene, "--model", model, "--samples", "1", "--width", "64", "--height", "64",
            "--verbose", "--out", str(out)]
    pathlib.Path(cache_dir).mkdir(parents=True, exist_ok=True)
    r = subprocess.run(args, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise Refused(f"{' '.join(args)} failed ({r.returncode}): {r.stderr.strip().splitlines()[-1:]}")
    if "llvmpipe" not in r.stdout + r.stderr:
        raise Skipped("the device is not llvmpipe; its JIT code is not in Mesa's disk cache")
    return cached_objects(cache_dir)


def fragment_objects(fcomb, scene, models, work):
    """Each model's fragment-shader objects: what its render cached beyond the objects all the renders share."""
    caches = {m: run_render(fcomb, scene, m, work / m) for m in models}
    if len(models) < 2:
        caches["phong"] = run_render(fcomb, scene, "phong", work / "phong")  # a second model to find the common
    if not any(caches.values()):
        raise Skipped("Mesa's disk cache holds no ELF objects (disabled, or another cache format)")
    common = set.intersection(*(set(c) for c in caches.values()))
    out = {}
    for m in models:
        found = {h: o for h, o in caches[m].items() if h not in common}
        if not found:
            # Every render cached code; none of it is this model's own: all the models asked for compiled to the
            # same fragment code (or this Mesa's cache is not the one read here).
            raise Skipped(f"no fragment object of its own for model {m} (all the models' fragment code is shared, "
                          "or this Mesa's cache format is another)")
        out[m] = found
    return out


def kernel_objects(fcomb, kernel, baseline, work):
    cache = work / kernel
    run_bench(fcomb, [kernel], cache)
    found = {h: o for h, o in cached_objects(cache).items() if h not in baseline}
    if not found:
        raise Skipped(f"no new JIT object for kernel {kernel}: this Mesa's cache format is not the one read here")
    return found


COUNTS = ("total", "packed", "scalar", "divisions", "blends", "spills")


def markdown(results, driver, what="kernel", scene=None):
    lines = [f"| {what} | " + " | ".join(COUNTS) + " |", "|---|" + "---|" * len(COUNTS)]
    for k, s in results.items():
        lines.append(f"| `{k}` | " + " | ".join(str(s[c]) for c in COUNTS) + " |")
    if what == "kernel":
        lines += ["", f"Instructions in the JIT object of each throughput kernel (64 evaluations), {driver}."]
    else:
        lines += ["", f"Instructions in the JIT object of the renderer's fragment shader for each model (`fcomb render "
                      f"{scene} --samples 1`), {driver}."]
    return "\n".join(lines)


def table_mode(argv):
    block_name = "jit"
    if "--block" in argv:
        i = argv.index("--block")
        if i + 1 >= len(argv) or argv[i + 1] not in ("jit", "jit-fragment"):
            raise Refused("--block must be jit or jit-fragment")
        block_name = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--check"):
        raise Refused("usage: lavapipe_jit.py table JSON DOC [--block jit|jit-fragment] [--check]")
    BEGIN, END = f"<!-- BEGIN generated:{block_name} -->", f"<!-- END generated:{block_name} -->"
    try:
        data = json.loads(pathlib.Path(argv[0]).read_text())
        doc = pathlib.Path(argv[1]).read_text()
        if block_name == "jit":
            block = markdown(data["kernels"], data["driver"])
        else:
            block = markdown(data["fragment_shaders"], data["driver"], what="model", scene=data["scene"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise Refused(f"{e.__class__.__name__}: {e}")
    if BEGIN not in doc or END not in doc:
        raise Refused(f"{argv[1]} has no generated:{block_name} block")
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = f"{head}{BEGIN}\n{block}\n{END}{tail}"
    if len(argv) == 3:
        if new != doc:
            print(f"lavapipe_jit: {argv[1]}'s {block_name} block differs from {argv[0]} (run without --check)",
                  file=sys.stderr)
            return 1
        return 0
    pathlib.Path(argv[1]).write_text(new)
    return 0


def moved(results, against, driver, key="kernels"):
    """Kernels (or fragment shaders) whose counts moved more than 10 % from a committed summary of the same
    driver."""
    data = json.loads(pathlib.Path(against).read_text())
    if data.get("driver") != driver:
        print(f"lavapipe_jit: {against} was made by {data.get('driver')}, not {driver}: counts not compared")
        return []
    bad = []
    for k, s in results.items():
        ref = data[key].get(k)
        if ref is None:
            raise Refused(f"{against} has no kernel {k}")
        for c in ("total", "divisions", "blends", "spills"):
            if abs(s[c] - ref[c]) > 0.1 * max(ref[c], 10):
                bad.append(f"{k} {c} {s[c]} (committed {ref[c]})")
    return bad


def fragment_mode(a):
    with tempfile.TemporaryDirectory(prefix="fcomb-jit-fragment-") as tmp:
        work = pathlib.Path(tmp)
        objects = fragment_objects(a.fcomb, a.scene, a.model, work)
        results = {}
        for m in a.model:
            lines = [line for obj in objects[m].values() for line in disassemble(obj)]
            results[m] = summarise(lines)
            if a.asm_dir:
                pathlib.Path(a.asm_dir).mkdir(parents=True, exist_ok=True)
                (pathlib.Path(a.asm_dir) / f"fragment_{m}.s").write_text("\n".join(lines) + "\n")
    r = subprocess.run([a.fcomb, "devices"], capture_output=True, text=True)
    found = re.search(r"'([^']*llvmpipe[^']*)'.*driver \S+ \((.*)\)\s*$", r.stdout, re.M)
    driver = f"{found.group(1)}, {found.group(2)}" if found else "llvmpipe"
    scene = pathlib.Path(a.scene).name
    print(markdown(results, driver, what="model", scene=scene))
    if a.json:
        data = {"driver": driver, "scene": scene, "fragment_shaders": results}
        pathlib.Path(a.json).write_text(json.dumps(data, indent=2) + "\n")
    return check_outcome([], results, a.against, driver, "fragment_shaders") if a.against else 0


def check_outcome(bad, results, against, driver, key):
    """Exit code of a check: 1 with the failures `bad` plus the counts that moved from `against`, printed."""
    try:
        bad = bad + [f"moved more than 10 %: {m}" for m in (moved(results, against, driver, key) if against else [])]
    except (OSError, ValueError, KeyError, Refused) as e:
        print(f"lavapipe_jit: error: {against}: {e}", file=sys.stderr)
        return 2
    for b in bad:
        print(f"lavapipe_jit: check failed: {b}", file=sys.stderr)
    return 1 if bad else 0


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "table":
        try:
            return table_mode(sys.argv[2:])
        except Refused as e:
            print(f"lavapipe_jit: error: {e}", file=sys.stderr)
            return 2
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=["summary", "check", "fragment"])
    ap.add_argument("fcomb", help="the fcomb-core (or fcomb) binary; fragment: fcomb (it renders)")
    ap.add_argument("--kernel", action="append", help="a bench kernel name (repeatable)")
    ap.add_argument("--model", action="append", help="fragment: a shading model name (repeatable)")
    ap.add_argument("--scene", help="fragment: the glTF scene to render")
    ap.add_argument("--max-scalar", type=int, help="check: most scalar float arithmetic instructions allowed")
    ap.add_argument("--asm-dir", help="write each kernel's disassembly here as <kernel>.s")
    ap.add_argument("--json", help="write the summaries here")
    ap.add_argument("--against", help="check, fragment: a committed summary (--json) to compare the counts with")
    try:
        a = ap.parse_args()
    except SystemExit as e:
        return 2 if e.code else 0
    try:
        if a.mode == "check" and a.max_scalar is None:
            raise Refused("check needs --max-scalar")
        if a.mode == "fragment" and (not a.model or not a.scene):
            raise Refused("fragment needs --scene and at least one --model")
        if a.mode != "fragment" and not a.kernel:
            raise Refused(f"{a.mode} needs at least one --kernel")
        for tool in ("zstd", "objdump"):
            if shutil.which(tool) is None:
                raise Refused(f"{tool} not found (tools/setup.sh installs it)")
        if not os.access(a.fcomb, os.X_OK):
            raise Refused(f"{a.fcomb}: not an executable")
        if a.mode == "fragment":
            return fragment_mode(a)
        with tempfile.TemporaryDirectory(prefix="fcomb-jit-") as tmp:
            work = pathlib.Path(tmp)
            driver = run_bench(a.fcomb, ["blinn_phong"], work / "baseline")
            baseline = cached_objects(work / "baseline")
            if not baseline:
                raise Skipped("Mesa's disk cache holds no ELF objects (disabled, or another cache format)")
            results = {}  # in --kernel order
            for k in a.kernel:
                objs = kernel_objects(a.fcomb, k, baseline, work)
                lines = [line for obj in objs.values() for line in disassemble(obj)]
                results[k] = summarise(lines)
                if a.asm_dir:
                    pathlib.Path(a.asm_dir).mkdir(parents=True, exist_ok=True)
                    (pathlib.Path(a.asm_dir) / f"{k}.s").write_text("\n".join(lines) + "\n")
    except Refused as e:
        print(f"lavapipe_jit: error: {e}", file=sys.stderr)
        return 2
    except Skipped as e:
        print(f"lavapipe_jit: skipped: {e}")
        return SKIP
    print(markdown(results, driver))
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps({"driver": driver, "kernels": results}, indent=2) + "\n")
    if a.mode == "check":
        bad = [f"kernel {k} has {s['scalar']} scalar float ops (> {a.max_scalar}): its arithmetic runs lane by lane"
               for k, s in results.items() if s["scalar"] > a.max_scalar]
        return check_outcome(bad, results, a.against, driver, "kernels")
    return 0


if __name__ == "__main__":
    sys.exit(main())
