#!/usr/bin/env python3
"""Read the x86 code that lavapipe's LLVM JIT made for a benchmark kernel, and summarise it.

Mesa's release builds print no NIR or LLVM IR (NIR_DEBUG and GALLIVM_DEBUG exist only in debug builds), but
llvmpipe keeps every compiled shader in its disk cache as the ELF object LLVM emitted (zstd-compressed after a
small header). This tool runs `fcomb-core bench --quick` once with only the always-run kernels and once per
requested kernel, each into its own fresh cache (MESA_SHADER_CACHE_DIR), takes the objects the second run added,
disassembles them with objdump and counts what matters for cost on an 8-lane (256-bit) target:

  packed    8-lane float ops (v...ps)            scalar    one-lane float arithmetic (vaddss, vdivss, ...)
  divisions vdivps (+ vdivss)                    blends    vblendvps, vblendmps (selects, llvmpipe's exec masks)
  spills    ymm moves to or from the stack       total     every instruction in the object

The code LLVM makes depends on the CPU it JITs for: on an AVX-512 CPU llvmpipe still runs 256-bit vectors, but
EVEX encoding gives it 32 vector registers instead of AVX2's 16, so the same shader spills far less. Every summary
therefore names its CPU kind (`cpu`: the ISA LLVM targeted, its vector registers, the CPU model), a committed file
holds one entry per CPU kind (`runs`), --json replaces only this machine's kind, and counts are compared only with
the committed entry of the same driver and CPU kind; where none exists the comparison is skipped, said, and passes.

Usage:
  lavapipe_jit.py summary FCOMB_CORE --kernel NAME [--kernel NAME ...] [--asm-dir DIR] [--json FILE]
  lavapipe_jit.py check FCOMB_CORE --kernel NAME [...] --max-scalar N [--against JSON]
      exit 1 when a kernel has more than N scalar float arithmetic instructions: the benchmark's arithmetic has
      been moved into llvmpipe's per-lane store loop (shaders/bench/keep_vector.glsl says why), so its timing
      would measure the store; with --against, also when a count moved more than 10 % from a committed summary
      made by the same driver on the same CPU kind (the counts are deterministic for one Mesa, LLVM and CPU kind).
  lavapipe_jit.py fragment FCOMB --scene GLTF --model NAME [--model NAME ...] [--asm-dir DIR] [--json FILE]
                  [--against JSON]
      the same counts for the renderer's fragment shader: `fcomb render GLTF --model NAME --shading paper
      --samples 1` (64x64)
      into a fresh cache per model; the objects every model's cache shares (the vertex shader) are dropped, what
      is left is that model's fragment shader (the lobe inside the light loop, with the material read and the
      rest of the shading). With --against, exit 1 when a count moved more than 10 % from a committed summary
      made by the same driver on the same CPU kind.
  lavapipe_jit.py cpu
      print this machine's CPU kind as the summaries record it (JSON).
  lavapipe_jit.py table JSON DOC [--block NAME] [--check]
      write (or check) DOC's block between <!-- BEGIN generated:NAME --> and <!-- END generated:NAME -->
      (NAME: jit, the default, or jit-fragment): one table per CPU kind in the file.
Exit codes: 0 success, 1 a check failed, 2 bad usage or input (no zstd/objdump, the run failed), 77 skipped (the
device is not llvmpipe, or its cache holds no ELF objects: another Mesa's cache format).
"""
import argparse
import collections
import hashlib
import json
import os
import pathlib
import platform
import re
import shutil
import subprocess
import sys
import tempfile

from fcomb_tools import BadInput, update_block, write_atomically

ZSTD_MAGIC = b"\x28\xb5\x2f\xfd"
SCALAR_ARITH = re.compile(r"^v(add|sub|mul|div|sqrt|min|max|fmadd\w*|fmsub\w*|fnmadd\w*)ss$")
SKIP = 77


class Refused(Exception):
    """A bad input or an environment the tool cannot work in (exit 2)."""


class Skipped(Exception):
    """Not lavapipe or not its cache format (exit 77)."""


def cpu_kind(cpuinfo="/proc/cpuinfo"):
    """The CPU kind LLVM compiles llvmpipe's shaders for: the ISA it targets and how many vector registers that
    gives it, and the CPU model. LLVM JITs for the host CPU (its features, not a fixed baseline), so on x86-64 the
    CPU flags decide: AVX-512F with AVX-512VL means EVEX-encoded 256-bit code with 32 ymm registers."""
    try:
        text = pathlib.Path(cpuinfo).read_text(errors="replace")
    except OSError:
        text = ""
    fields = {}
    for line in text.splitlines():
        key, _, value = line.partition(":")
        fields.setdefault(key.strip(), value.strip())
    flags = set(fields.get("flags", "").split())
    model = fields.get("model name") or platform.processor() or "unknown"
    if {"avx512f", "avx512vl"} <= flags:
        isa, registers = "AVX-512", 32
    elif "avx2" in flags:
        isa, registers = "AVX2", 16
    elif "avx" in flags:
        isa, registers = "AVX", 16
    else:
        isa, registers = platform.machine() or "unknown", None
    return {"isa": isa, "vector_registers": registers, "model": model}


def registers_seen(lines):
    """How many ymm registers the code names (the highest index + 1): the JIT code's own evidence of the kind."""
    found = [int(m) for line in lines for m in re.findall(r"\bymm(\d+)\b", line)]
    return max(found) + 1 if found else 0


def same_kind(a, b):
    return a is not None and b is not None and (a.get("isa"), a.get("vector_registers")) == (
        b.get("isa"), b.get("vector_registers"))


def kind_label(cpu):
    if not cpu:
        return "CPU kind not recorded"
    regs = cpu.get("vector_registers")
    return f"{cpu.get('isa')} ({regs} vector registers), {cpu.get('model')}" if regs else f"{cpu.get('isa')}, " \
        f"{cpu.get('model')}"


def load_runs(path):
    """The runs in a committed summary: `{"runs": [...]}`, one per driver and CPU kind."""
    data = json.loads(pathlib.Path(path).read_text())
    runs = data.get("runs")
    if not isinstance(runs, list):
        raise ValueError(f"{path}: no \"runs\" list")
    return runs


def save_run(path, run):
    """Write `run` into the summary at `path`, replacing the entry of the same driver and CPU kind only: what other
    CPU kinds committed stays."""
    target = pathlib.Path(path)
    runs = load_runs(target) if target.exists() else []
    runs = [r for r in runs if not (r.get("driver") == run["driver"] and same_kind(r.get("cpu"), run["cpu"]))]
    runs.append(run)
    write_atomically(target, json.dumps({"runs": runs}, indent=2) + "\n")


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
    spills = sum(1 for line in lines if re.search(r"\tvmov(aps|ups|dqa|dq[au](32|64))\s+(ymm\d+,YMMWORD PTR \[rsp|"
                                                     r"YMMWORD PTR \[rsp[^\]]*\],ymm)", line))
    return {
        "total": sum(ops.values()),
        "packed": sum(v for k, v in ops.items() if k.startswith("v") and k.endswith("ps")),
        "scalar": sum(v for k, v in ops.items() if SCALAR_ARITH.match(k)),
        "divisions": ops["vdivps"] + ops["vdivss"],
        "blends": ops["vblendvps"] + ops["vblendmps"],
        "spills": spills,
    }


def run_render(fcomb, scene, model, cache_dir):
    env = dict(os.environ, MESA_SHADER_CACHE_DIR=str(cache_dir))
    env.pop("MESA_SHADER_CACHE_DISABLE", None)
    env.pop("MESA_DISK_CACHE_SINGLE_FILE", None)
    out = pathlib.Path(cache_dir) / "render.png"
    # --shading paper: the shading the committed summaries were made with (the Teapot's Fig. 8 set-up).
    args = [fcomb, "render", scene, "--model", model, "--shading", "paper", "--samples", "1", "--width", "64",
            "--height", "64", "--verbose", "--out", str(out)]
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


def markdown(results, driver, what="kernel", scene=None, cpu=None):
    lines = [f"| {what} | " + " | ".join(COUNTS) + " |", "|---|" + "---|" * len(COUNTS)]
    for k, s in results.items():
        lines.append(f"| `{k}` | " + " | ".join(str(s[c]) for c in COUNTS) + " |")
    on = f"{driver}, on {kind_label(cpu)}"
    if what == "kernel":
        lines += ["", f"Instructions in the JIT object of each throughput kernel (64 evaluations), {on}."]
    else:
        lines += ["", f"Instructions in the JIT object of the renderer's fragment shader for each model (`fcomb render "
                      f"{scene} --shading paper --samples 1`), {on}."]
    return "\n".join(lines)


def runs_markdown(runs, block_name):
    """One table per CPU kind in the committed file, each under a line naming the kind."""
    parts = []
    for r in runs:
        cpu = r.get("cpu")
        head = f"**{cpu.get('isa')}**" if cpu else "**CPU kind not recorded**"
        if block_name == "jit":
            table = markdown(r["kernels"], r["driver"], cpu=cpu)
        else:
            table = markdown(r["fragment_shaders"], r["driver"], what="model", scene=r["scene"], cpu=cpu)
        parts.append(f"{head}\n\n{table}")
    return "\n\n".join(parts)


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
    try:
        block = runs_markdown(load_runs(argv[0]), block_name)
        same = update_block(argv[1], block_name, block, check=len(argv) == 3)
    except BadInput as e:
        raise Refused(str(e))
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
        raise Refused(f"{e.__class__.__name__}: {e}")
    if not same:
        print(f"lavapipe_jit: {argv[1]}'s {block_name} block differs from {argv[0]} (run without --check)",
              file=sys.stderr)
        return 1
    return 0


def moved(results, against, driver, cpu, key="kernels"):
    """Kernels (or fragment shaders) whose counts moved more than 10 % from the committed summary of the same
    driver and CPU kind; none (said) where the file has no summary of this kind."""
    runs = load_runs(against)
    ref_run = next((r for r in runs if r.get("driver") == driver and same_kind(r.get("cpu"), cpu)), None)
    if ref_run is None:
        kinds = "; ".join(f"{r.get('driver')} on {kind_label(r.get('cpu'))}" for r in runs) or "none"
        print(f"lavapipe_jit: {against} has no summary made by {driver} on {kind_label(cpu)} (it has: {kinds}): "
              "counts not compared")
        return []
    bad = []
    for k, s in results.items():
        ref = ref_run[key].get(k)
        if ref is None:
            raise Refused(f"{against} has no kernel {k} for {kind_label(cpu)}")
        for c in ("total", "divisions", "blends", "spills"):
            if abs(s[c] - ref[c]) > 0.1 * max(ref[c], 10):
                bad.append(f"{k} {c} {s[c]} (committed {ref[c]}, {kind_label(cpu)})")
    return bad


def this_cpu(all_lines):
    cpu = cpu_kind()
    cpu["registers_seen"] = registers_seen(all_lines)
    return cpu


def fragment_mode(a):
    all_lines = []
    with tempfile.TemporaryDirectory(prefix="fcomb-jit-fragment-") as tmp:
        work = pathlib.Path(tmp)
        objects = fragment_objects(a.fcomb, a.scene, a.model, work)
        results = {}
        for m in a.model:
            lines = [line for obj in objects[m].values() for line in disassemble(obj)]
            all_lines += lines
            results[m] = summarise(lines)
            if a.asm_dir:
                pathlib.Path(a.asm_dir).mkdir(parents=True, exist_ok=True)
                (pathlib.Path(a.asm_dir) / f"fragment_{m}.s").write_text("\n".join(lines) + "\n")
    r = subprocess.run([a.fcomb, "devices"], capture_output=True, text=True)
    found = re.search(r"'([^']*llvmpipe[^']*)'.*driver \S+ \((.*)\)\s*$", r.stdout, re.M)
    driver = f"{found.group(1)}, {found.group(2)}" if found else "llvmpipe"
    scene = pathlib.Path(a.scene).name
    cpu = this_cpu(all_lines)
    print(markdown(results, driver, what="model", scene=scene, cpu=cpu))
    if a.json:
        save_run(a.json, {"driver": driver, "cpu": cpu, "scene": scene, "fragment_shaders": results})
    return check_outcome([], results, a.against, driver, cpu, "fragment_shaders") if a.against else 0


def check_outcome(bad, results, against, driver, cpu, key):
    """Exit code of a check: 1 with the failures `bad` plus the counts that moved from `against`, printed."""
    try:
        bad = bad + [f"moved more than 10 %: {m}" for m in (moved(results, against, driver, cpu, key)
                                                             if against else [])]
    except (OSError, ValueError, KeyError, TypeError, AttributeError, Refused) as e:
        print(f"lavapipe_jit: error: {against}: {e}", file=sys.stderr)
        return 2
    for b in bad:
        print(f"lavapipe_jit: check failed: {b}", file=sys.stderr)
    return 1 if bad else 0


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "cpu":
        print(json.dumps(cpu_kind()))
        return 0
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
            all_lines = []
            for k in a.kernel:
                objs = kernel_objects(a.fcomb, k, baseline, work)
                lines = [line for obj in objs.values() for line in disassemble(obj)]
                all_lines += lines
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
    cpu = this_cpu(all_lines)
    print(markdown(results, driver, cpu=cpu))
    if a.json:
        save_run(a.json, {"driver": driver, "cpu": cpu, "kernels": results})
    if a.mode == "check":
        bad = [f"kernel {k} has {s['scalar']} scalar float ops (> {a.max_scalar}): its arithmetic runs lane by lane"
               for k, s in results.items() if s["scalar"] > a.max_scalar]
        return check_outcome(bad, results, a.against, driver, cpu, "kernels")
    return 0


if __name__ == "__main__":
    sys.exit(main())
