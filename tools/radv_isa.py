#!/usr/bin/env python3
"""Count the AMD GPU code Mesa's RADV/ACO compiler makes for every fcomb model, on null hardware (no GPU needed).

RADV creates a device on "null hardware" when RADV_FORCE_FAMILY names a GPU family: it compiles pipelines exactly as
for that GPU (ACO, the production compiler) but has no memory and no queue behind them. `fcomb isa` (host/isa/)
builds every benchmark throughput kernel and the renderer's fragment pipelines there, allocating nothing, and with
RADV_DEBUG=shaders,shaderstats RADV prints each shader's ACO disassembly and statistics to stderr between the
command's "fcomb-isa: begin ID" / "fcomb-isa: end ID" lines. This tool runs it once per family, splits the dump per
shader (the compute shader of a kernel, the pixel shader of a fragment pipeline) and counts:

  valu, salu, smem, vmem, lds, export, control    instructions by unit (control: waits, branches, s_endpgm, ...)
  trans {v_exp_f32: k, ...}                       transcendentals by kind (quarter rate)
  quarter_rate_int                                v_mul_lo/hi_u32/i32, v_mad_u64_u32 ... (quarter rate too)
  vgprs, sgprs, spilled_*, scratch_bytes, lds     RADV's shader statistics (VGPRs/SGPRs as allocated)
  waves_per_simd                                  occupancy from the VGPRs: min(max waves, VGPR file / VGPRs)
  issue_cycles                                    every VALU instruction 1 issue slot per wave, the quarter-rate
                                                  ones 4: valu + 3 (trans + quarter_rate_int)
  aco_latency, aco_inverse_throughput             ACO's own static estimates, as it prints them

and the lobe's own share: a kernel minus the empty-lobe kernel ("empty", bench kernel id 100), divided by the
kernel's evaluations (ITERATIONS); a fragment pipeline minus the no-specular one (the same id, fcomb_specular
returns 0) of the same shading mode, once per light-loop iteration. docs/gpu-isa.md has the rates' sources, the
tables and what they predict.

Usage:
  radv_isa.py run FCOMB [--family F ...] [--json FILE] [--against JSON] [--raw-dir DIR] [--iterations N]
      run `FCOMB isa` (fcomb or fcomb-core) on each family (default: navi21 vega10 gfx1100), print the tables; --json
      writes the runs into FILE, replacing only the entries of the same Mesa version and family; --against exits 1
      when a count moved more than 10 % (of max(count, 10)) from the committed entry of the same Mesa version and
      family (families without one are said and not compared); --raw-dir keeps each family's stderr.
  radv_isa.py survey FCOMB [--family F ...] [--json FILE]
      which families compile every pipeline on this Mesa's null device (default: navi21 vega10 navi10 navi22 raven
      polaris10 gfx1100 navi31) and which abort; --json records it beside the runs.
  radv_isa.py compare NEW_JSON COMMITTED_JSON
      the --against comparison between two files (exit 1 when a count moved).
  radv_isa.py table JSON DOC [--check]
      write (or check) DOC's block between <!-- BEGIN generated:radv-isa --> and <!-- END generated:radv-isa -->.
  radv_isa.py plot JSON --conform CONFORM_JSON --out DIR [--band "[32, 100)"|all]
      a Pareto plot per family: the lobe's predicted issue cycles per evaluation against its max abs error on the
      GPU in one n band of the conformance run (default [32, 100), the README speed table's; all: every n in
      [1, 10000]), written to DIR/radv_isa_pareto_<family>.png.
  radv_isa.py costs JSON --family F --out COSTS_JSON [--measured BENCH_JSON]
      the predicted costs of one family as a `fcomb bench --json`-shaped file (each kernel's lobe issue cycles / pow's,
      as the coherent throughput run's ratio_to_pow median), so `fcomb render --max-error E --costs COSTS_JSON`
      picks the cheapest model within E for that GPU as predicted, without a GPU (docs/gpu-isa.md); --measured prints
      the prediction beside a benchmark of that GPU (what tools/device-check.sh does on a lent AMD GPU).
Exit codes: 0 success, 1 a check failed, 2 bad usage or input, 77 skipped (no RADV driver or no null device here).
"""
import argparse
import collections
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile

from fcomb_tools import BadInput, atomic_path, load_json, update_block, write_atomically

PROG = "radv_isa"
SKIP = 77
DEFAULT_ICD = "/usr/share/vulkan/icd.d/radeon_icd.x86_64.json"
DEFAULT_FAMILIES = ("navi21", "vega10", "gfx1100")
SURVEY_FAMILIES = ("navi21", "vega10", "navi10", "navi22", "raven", "polaris10", "gfx1100", "navi31")
BLOCK = "radv-isa"

# Per family, as Mesa encodes them for RADV (src/amd/common/ac_gpu_info.c; the null winsys uses the same numbers):
# the gfx level, the architecture, the vector register file per SIMD in wave64 VGPRs (GCN: 64 KiB per SIMD16 =
# 256; RDNA 1/2: 128 KiB per SIMD32 = 512; RDNA3 Navi31/32: 192 KiB = 768) and the most wave64 waves a SIMD holds.
FAMILIES = {
    "tonga": ("GFX8", "GCN3", 256, 10), "fiji": ("GFX8", "GCN3", 256, 10),
    "polaris10": ("GFX8", "GCN4", 256, 8), "polaris11": ("GFX8", "GCN4", 256, 8),
    "polaris12": ("GFX8", "GCN4", 256, 8), "vegam": ("GFX8", "GCN4", 256, 8),
    "vega10": ("GFX9", "GCN5 (Vega)", 256, 10), "vega12": ("GFX9", "GCN5 (Vega)", 256, 10),
    "vega20": ("GFX9", "GCN5 (Vega)", 256, 10), "raven": ("GFX9", "GCN5 (Vega)", 256, 10),
    "raven2": ("GFX9", "GCN5 (Vega)", 256, 10), "renoir": ("GFX9", "GCN5 (Vega)", 256, 10),
    "navi10": ("GFX10", "RDNA1", 512, 20), "navi12": ("GFX10", "RDNA1", 512, 20), "navi14": ("GFX10", "RDNA1", 512, 20),
    "navi21": ("GFX10.3", "RDNA2", 512, 16), "navi22": ("GFX10.3", "RDNA2", 512, 16),
    "navi23": ("GFX10.3", "RDNA2", 512, 16), "navi24": ("GFX10.3", "RDNA2", 512, 16),
    "vangogh": ("GFX10.3", "RDNA2", 512, 16), "rembrandt": ("GFX10.3", "RDNA2", 512, 16),
    "gfx1100": ("GFX11", "RDNA3", 768, 16), "gfx1101": ("GFX11", "RDNA3", 768, 16),
    "gfx1102": ("GFX11", "RDNA3", 512, 16),
}

# Transcendentals: the VOP1 ops AMD's ISA guides list with the transcendental unit (exp, log, rcp, rsq, sqrt, sin,
# cos and their legacy/iflag/f16 forms). Quarter rate: LLVM's AMDGPU scheduling model, SISchedule.td, "F16 or F32
# transcendental instructions (these are quarter rate)" (WriteTrans32); AMD's RDNA performance guide
# (gpuopen.com/learn/rdna-performance-guide) says the same of rcp/sqrt/log/exp/sin/cos. docs/gpu-isa.md says what
# was and was not read.
TRANS = re.compile(r"^v_(exp|log|rcp|rsq|sqrt|sin|cos)(_legacy|_iflag|_clamp)?_f(16|32)$")
# The other quarter-rate VALU ops of WriteQuarterRate32 in the same file (32-bit integer multiplies).
QUARTER_INT = re.compile(r"^v_(mul_lo_u32|mul_lo_i32|mul_hi_u32|mul_hi_i32|mad_u64_u32|mad_i64_i32)$")
ENCODING_SUFFIX = re.compile(r"_(e32|e64|sdwa|dpp|dpp8)$")
SMEM = re.compile(r"^s_(load|buffer_load|store|buffer_store|scratch_load|scratch_store|dcache|memtime|memrealtime|"
                  r"atc_probe)")
CONTROL = re.compile(r"^s_(waitcnt\w*|nop|endpgm\w*|branch|cbranch\w*|clause|sendmsg\w*|barrier|setprio|sleep|"
                     r"inst_prefetch|set_inst_prefetch_distance|code_end|trap|icache_inv|delay_alu|setpc_b64|"
                     r"swappc_b64|getpc_b64|ttracedata\w*)$")
VMEM = re.compile(r"^(buffer|tbuffer|global|flat|scratch|image)_")
STATS_KEYS = {
    "SGPRs": "sgprs", "VGPRs": "vgprs", "Spilled SGPRs": "spilled_sgprs", "Spilled VGPRs": "spilled_vgprs",
    "Code size": "code_size", "LDS size": "lds_bytes", "Scratch size": "scratch_bytes",
    "Subgroups per SIMD": "radv_subgroups_per_simd", "Instructions": "instructions", "Latency": "aco_latency",
    "Inverse Throughput": "aco_inverse_throughput", "Pre-Sched VGPRs": "pre_sched_vgprs",
    "Pre-Sched SGPRs": "pre_sched_sgprs",
}
# What --against compares (more than 10 % of max(committed, 10) moved fails).
COMPARED = ("valu", "salu", "trans_total", "vgprs", "sgprs", "scratch_bytes", "issue_cycles")


class Refused(Exception):
    """Bad usage or input, or a run that failed (exit 2)."""


class Skipped(Exception):
    """No RADV null device here (exit 77)."""


# ---------------------------------------------------------------------------------------------------- parsing


def instructions(lines):
    """[(mnemonic, line)] and {label: index of the next instruction} of one disassembly."""
    out, labels = [], {}
    for line in lines:
        text = line.split(";", 1)[0].strip()
        if not text:
            continue
        if text.endswith(":"):
            labels[text[:-1]] = len(out)
            continue
        out.append((text.split()[0], text))
    return out, labels


def loops_of(code, labels):
    """[(first, last)] instruction index ranges closed by a backward branch (ACO's loops)."""
    found = []
    for j, (m, text) in enumerate(code):
        if m.startswith("s_branch") or m.startswith("s_cbranch"):
            target = text.split()[-1]
            if target in labels and labels[target] <= j:
                found.append((labels[target], j))
    return found


def count_instructions(lines, loop_trips=1):
    """Counts by unit, transcendentals by kind (encoding suffix dropped: v_exp_f32_e32 is v_exp_f32). An instruction
    inside a loop counts loop_trips times: a benchmark kernel's one loop is its k loop, ITERATIONS / 4 trips, where
    the compiler kept it (throughput_f16.comp and throughput_pieces.comp do not ask for [[unroll]]); the fragment
    shader's light loop counts once (per light)."""
    code, labels = instructions(lines)
    loops = loops_of(code, labels)
    if loop_trips != 1 and len(loops) > 1:
        raise Refused(f"{len(loops)} loops in a kernel: which one is the k loop is not known")
    weight = [1] * len(code)
    for first, last in loops:
        for k in range(first, last + 1):
            weight[k] = loop_trips
    c = collections.Counter()
    trans = collections.Counter()
    wave32 = False
    for (m, text), w in zip(code, weight):
        if "exec_lo" in text:
            wave32 = True
        base = ENCODING_SUFFIX.sub("", m)
        if m.startswith("v_"):
            c["valu"] += w
            c["valu_static"] += 1
            if TRANS.match(base):
                trans[base] += w
            elif QUARTER_INT.match(base):
                c["quarter_rate_int"] += w
            if "_f64" in base:
                c["f64"] += w
        elif m.startswith("s_"):
            if SMEM.match(m):
                c["smem"] += w
            elif CONTROL.match(m):
                c["control"] += w
            else:
                c["salu"] += w
        elif VMEM.match(m):
            c["vmem"] += w
        elif m.startswith("ds_") or m.startswith("lds_"):  # lds_param_load: GFX11's interpolation inputs
            c["lds"] += w
        elif m == "exp":
            c["export"] += w
        else:
            c["other"] += w
    out = {k: c.get(k, 0) for k in ("valu", "valu_static", "salu", "smem", "vmem", "lds", "export", "control",
                                    "other", "quarter_rate_int", "f64")}
    out["trans"] = dict(sorted(trans.items()))
    out["trans_total"] = sum(trans.values())
    out["wave_size"] = 32 if wave32 else 64
    out["loops"] = [{"valu": sum(1 for m, _ in code[a:b + 1] if m.startswith("v_")),
                     "counted": loop_trips if loop_trips != 1 else "once (per light)"} for a, b in loops]
    return out


def split_stages(lines):
    """{stage name: {"disasm": [...], "stats": {...}}} from one pipeline's part of the dump. A disassembly is the
    lines after "<Stage>\\ndisasm:" up to a blank line; the statistics the "Key: value" lines after
    "<Stage>:\\n*** SHADER STATS ***"."""
    stages = {}
    i = 0
    while i < len(lines):
        line = lines[i]
        if i + 1 < len(lines) and lines[i + 1].strip() == "disasm:" and line.strip():
            name = line.strip()
            body = []
            i += 2
            while i < len(lines) and lines[i].strip():
                body.append(lines[i])
                i += 1
            stages.setdefault(name, {})["disasm"] = body
            continue
        if i + 1 < len(lines) and lines[i + 1].strip() == "*** SHADER STATS ***" and line.strip().endswith(":"):
            name = line.strip()[:-1]
            stats = {}
            i += 2
            while i < len(lines) and not lines[i].startswith("****"):
                key, sep, value = lines[i].partition(":")
                if sep and key.strip() in STATS_KEYS:
                    try:
                        stats[STATS_KEYS[key.strip()]] = int(value.strip())
                    except ValueError:
                        pass
                i += 1
            stages.setdefault(name, {})["stats"] = stats
        i += 1
    return stages


def split_pipelines(text):
    """{pipeline id: [lines]} between the command's begin/end markers (the driver's own start-up output dropped)."""
    out = {}
    current = None
    for line in text.splitlines():
        if line.startswith("fcomb-isa: begin "):
            current = line[len("fcomb-isa: begin "):].strip()
            out[current] = []
        elif line.startswith("fcomb-isa: end "):
            current = None
        elif current is not None:
            out[current].append(line)
    return out


def occupancy(vgprs, family, wave_size=64):
    """Waves per SIMD the VGPR file allows: min(max waves, file / VGPRs as allocated). A wave32 VGPR is half a
    wave64 one, so wave32 doubles both the file and the limit (RDNA)."""
    info = FAMILIES.get(family)
    if info is None or not vgprs:
        return None
    _, _, file64, max_waves = info
    scale = 2 if wave_size == 32 else 1
    return min(max_waves * scale, file64 * scale // vgprs)


def shader_counts(lines, stage, family, loop_trips=1):
    stages = split_stages(lines)
    got = stages.get(stage)
    if got is None or "disasm" not in got:
        raise Refused(f"no {stage} disassembly in the dump (found: {', '.join(stages) or 'none'}); is RADV_DEBUG "
                      "honoured by this Mesa?")
    counts = count_instructions(got["disasm"], loop_trips)
    counts.update(got.get("stats", {}))
    counts["waves_per_simd"] = occupancy(counts.get("vgprs"), family, counts["wave_size"])
    counts["issue_cycles"] = counts["valu"] + 3 * (counts["trans_total"] + counts["quarter_rate_int"])
    return counts


# ---------------------------------------------------------------------------------------------------- derived


def lobe_shares(run):
    """Each pipeline's lobe share, put into run["pipelines"][id]["lobe"]: for kernels (K - empty) / ITERATIONS;
    for fragment pipelines (F - no-specular) of the same shading mode; and the ratio of its issue cycles to pow's
    (blinn_phong) in the same group."""
    pipes = run["pipelines"]
    iters = run["iterations"]

    def share(p, base, per):
        d = {k: (p[k] - base[k]) / per for k in ("valu", "salu", "trans_total", "issue_cycles")}
        # ACO's own estimate, where it is comparable: it assumes every loop runs 8 times (aco_statistics.cpp), so
        # a kernel that kept its 16-trip loop has none.
        aco = (p.get("aco_inverse_throughput"), base.get("aco_inverse_throughput"))
        d["aco_inverse_throughput"] = (aco[0] - aco[1]) / per if None not in aco and not p.get("loops") or (
            None not in aco and per == 1) else None
        kinds = set(p["trans"]) | set(base["trans"])
        d["trans"] = {k: (p["trans"].get(k, 0) - base["trans"].get(k, 0)) / per for k in sorted(kinds)}
        d["trans"] = {k: v for k, v in d["trans"].items() if v}
        return d

    groups = {"kernel": ("kernel/empty", iters, "kernel/blinn_phong"),
              "fragment/paper": ("fragment/paper/empty", 1, "fragment/paper/blinn_phong"),
              "fragment/gltf": ("fragment/gltf/empty", 1, "fragment/gltf/blinn_phong")}
    for prefix, (base_id, per, pow_id) in groups.items():
        base = pipes.get(base_id)
        if base is None or "valu" not in base:
            continue
        for pid, p in pipes.items():
            if pid.rsplit("/", 1)[0] == prefix and "valu" in p:
                p["lobe"] = share(p, base, per)
        pow_lobe = pipes.get(pow_id, {}).get("lobe", {})
        for pid, p in pipes.items():
            if pid.rsplit("/", 1)[0] == prefix and "lobe" in p:
                for key, ratio in (("issue_cycles", "ratio_to_pow"), ("aco_inverse_throughput", "aco_ratio_to_pow")):
                    mine, pows = p["lobe"].get(key), pow_lobe.get(key)
                    p["lobe"][ratio] = mine / pows if mine is not None and pows else None


# ---------------------------------------------------------------------------------------------------- running


def radv_env(family, icd, dump=True):
    env = dict(os.environ)
    env.update({"RADV_FORCE_FAMILY": family, "VK_DRIVER_FILES": icd, "VK_ICD_FILENAMES": icd,
                "MESA_SHADER_CACHE_DISABLE": "true", "NODEVICE_SELECT": "1"})
    env.pop("VK_LOADER_LAYERS_ENABLE", None)
    env.pop("RADV_DEBUG", None)
    if dump:
        env["RADV_DEBUG"] = "shaders,shaderstats"
    return env


def check_environment(fcomb, icd):
    if not os.access(fcomb, os.X_OK):
        raise Refused(f"{fcomb}: not an executable")
    if not pathlib.Path(icd).is_file():
        raise Skipped(f"no RADV driver here ({icd} is missing; Debian: mesa-vulkan-drivers)")


def run_isa(fcomb, family, icd, work, extra=(), dump=True):
    """(returncode, stdout, stderr, pipelines JSON or None) of one `fcomb isa` run on a family's null device."""
    listing = pathlib.Path(work) / f"{family}.pipelines.json"
    args = [fcomb, "isa", "--json", str(listing), *extra]
    r = subprocess.run(args, env=radv_env(family, icd, dump), capture_output=True, text=True, errors="replace")
    data = json.loads(listing.read_text()) if r.returncode == 0 and listing.exists() else None
    return r.returncode, r.stdout, r.stderr, data


def abort_reason(rc, stderr):
    lines = [ln for ln in stderr.splitlines() if ln.strip() and not ln.startswith("fcomb-isa:")]
    said = next((ln for ln in lines if "Unknown family" in ln or "radv" in ln.lower()), lines[-1] if lines else "")
    how = f"signal {-rc}" if rc < 0 else f"exit {rc}"
    return f"{how}: {said.strip()}" if said else how


def mesa_version(driver_info):
    m = re.search(r"Mesa [0-9][0-9.]*\S*", driver_info or "")
    return m.group(0) if m else (driver_info or "unknown")


def run_family(fcomb, family, icd, iterations, raw_dir):
    with tempfile.TemporaryDirectory(prefix="fcomb-radv-isa-") as work:
        rc, out, err, listing = run_isa(fcomb, family, icd, work, ["--iterations", str(iterations)])
    if raw_dir:
        pathlib.Path(raw_dir).mkdir(parents=True, exist_ok=True)
        (pathlib.Path(raw_dir) / f"{family}.stderr.txt").write_text(err)
    if rc != 0 or listing is None:
        return None, abort_reason(rc, err)
    if "Null hardware" not in listing.get("device", ""):
        raise Skipped(f"the device is '{listing.get('device')}', not RADV's null hardware")
    dumps = split_pipelines(err)
    pipelines = {}
    for p in listing["pipelines"]:
        pid = p["id"]
        meta = {k: p.get(k) for k in ("kind", "name", "label", "same_function_as", "probe", "brdf",
                                      "block_in_shader", "fp16", "shading", "model_id")}
        if p.get("skipped"):
            pipelines[pid] = {"meta": meta, "skipped": p["skipped"]}
            continue
        stage = "Compute Shader" if p["kind"] == "kernel" else "Pixel Shader"
        if pid not in dumps:
            raise Refused(f"{family}: no dump for {pid} (markers missing from stderr)")
        trips = listing.get("iterations", iterations) // 4 if p["kind"] == "kernel" else 1
        counts = shader_counts(dumps[pid], stage, family, trips)
        counts["meta"] = meta
        pipelines[pid] = counts
    gfx, arch, file64, max_waves = FAMILIES.get(family, ("unknown", "unknown", None, None))
    run = {"mesa": mesa_version(listing.get("driver_info")), "family": family, "device": listing.get("device"),
           "gfx_level": gfx, "architecture": arch, "wave64_vgprs_per_simd": file64,
           "max_wave64_per_simd": max_waves, "iterations": listing.get("iterations", iterations),
           "pipelines": pipelines}
    lobe_shares(run)
    return run, None


def load(path):
    data = json.loads(pathlib.Path(path).read_text())
    if not isinstance(data.get("runs"), list):
        raise ValueError(f"{path}: no \"runs\" list")
    return data


def save(path, runs=None, survey=None):
    """Write into `path`, replacing only the runs of the same Mesa version and family (and the survey of the same
    Mesa version): what other Mesa versions or families committed stays."""
    target = pathlib.Path(path)
    data = load(target) if target.exists() else {"runs": [], "surveys": []}
    data.setdefault("surveys", [])
    for run in runs or []:
        data["runs"] = [r for r in data["runs"] if (r["mesa"], r["family"]) != (run["mesa"], run["family"])]
        data["runs"].append(run)
    if survey:
        data["surveys"] = [s for s in data["surveys"] if s["mesa"] != survey["mesa"]] + [survey]
    data["runs"].sort(key=lambda r: (r["mesa"], r["family"]))
    data["method"] = METHOD
    write_atomically(target, json.dumps(data, indent=1) + "\n")


METHOD = {
    "tool": "tools/radv_isa.py (docs/gpu-isa.md)",
    "issue_cycles": "valu + 3 * (trans_total + quarter_rate_int): one issue slot per VALU instruction per wave, four "
                    "for the quarter-rate ones",
    "lobe": "kernels: (kernel - kernel/empty) / iterations; fragment pipelines: (pipeline - the no-specular pipeline "
            "of the same shading mode), the pixel shader only",
    "waves_per_simd": "min(max_wave64_per_simd, wave64_vgprs_per_simd // vgprs), doubled for wave32",
}


# ---------------------------------------------------------------------------------------------------- compare


def moved(run, committed_runs):
    """(compared, failures): the counts that moved more than 10 % (of max(committed, 10)) from the committed run of
    the same Mesa version and family; compared False (and said) where the file has none."""
    ref = next((r for r in committed_runs if (r["mesa"], r["family"]) == (run["mesa"], run["family"])), None)
    if ref is None:
        have = "; ".join(f"{r['family']} ({r['mesa']})" for r in committed_runs) or "none"
        print(f"{PROG}: no committed run of {run['family']} made by {run['mesa']} (committed: {have}): not compared")
        return False, []
    bad = []
    for pid, want in ref["pipelines"].items():
        got = run["pipelines"].get(pid)
        if got is None:
            bad.append(f"{run['family']} {pid}: not built any more (committed data has it)")
            continue
        if "skipped" in want or "skipped" in got:
            if ("skipped" in want) != ("skipped" in got):
                bad.append(f"{run['family']} {pid}: skipped {'now' if 'skipped' in got else 'before'} only")
            continue
        for k in COMPARED:
            a, b = got.get(k), want.get(k)
            if a is None or b is None:
                continue
            if abs(a - b) > 0.1 * max(abs(b), 10):
                bad.append(f"{run['family']} {pid} {k} {a} (committed {b}, {run['mesa']})")
    for pid in run["pipelines"]:
        if pid not in ref["pipelines"]:
            print(f"{PROG}: {run['family']} {pid} is new (not in the committed data): not compared")
    return True, bad


def report_moves(runs, against):
    try:
        committed = load(against)["runs"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise Refused(f"{against}: {e}")
    failures = []
    for run in runs:
        _, bad = moved(run, committed)
        failures += bad
    for b in failures:
        print(f"{PROG}: check failed: moved more than 10 %: {b}", file=sys.stderr)
    return 1 if failures else 0


# ---------------------------------------------------------------------------------------------------- tables


def fmt(v, spec="{:.2f}"):
    if v is None:
        return "—"
    return spec.format(v)


def trans_words(kinds):
    if not kinds:
        return "0"
    return ", ".join(f"{v:.3g} {re.sub(r'^v_|_f32$', '', k)}" for k, v in kinds.items())


def is_probe(meta):
    """A probe kernel: flagged so, or labelled so (bench/kernels.cpp labels schlick_unclamped a probe without the
    flag: it is not a usable lobe)."""
    return bool(meta.get("probe")) or "probe" in (meta.get("label") or "")


def library_rows(run):
    """The kernels that are the library's own rows (not formulations, not probes), "empty" first, in kernel order."""
    return [(pid, p) for pid, p in run["pipelines"].items()
            if pid.startswith("kernel/") and not p["meta"].get("same_function_as") and not p["meta"].get("probe")]


def run_table(run):
    pipes = run["pipelines"]
    head = (f"**{run['family']}** — {run['gfx_level']}, {run['architecture']}; {run['device']}, {run['mesa']}; "
            f"{pipes.get('kernel/empty', {}).get('wave_size', 64)}-wide waves; VGPR file "
            f"{run['wave64_vgprs_per_simd']} wave64 registers per SIMD, at most {run['max_wave64_per_simd']} waves")
    cols = ["model", "VALU / eval", "transcendentals / eval", "issue cycles / eval", "÷ pow", "ACO's estimate / eval",
            "÷ pow", "kernel VALU / SALU", "VGPRs / SGPRs", "scratch", "waves / SIMD", "PS paper: cycles, ÷ pow",
            "PS gltf: cycles, ÷ pow", "PS VGPRs / waves: paper, gltf"]
    lines = [head, "", "| " + " | ".join(cols) + " |", "|---|" + "---:|" * (len(cols) - 1)]

    def ps(p):
        if "issue_cycles" not in p:
            return "—"
        if p["meta"]["name"] == "empty":
            return f"{p['issue_cycles']} (whole shader)"
        lobe = p.get("lobe", {})
        return f"{fmt(lobe.get('issue_cycles'), '{:.0f}')}, {fmt(lobe.get('ratio_to_pow'))}"

    def ps_regs(*shaders):
        got = [f"{q['vgprs']} / {q['waves_per_simd']}" for q in shaders if "vgprs" in q]
        return ", ".join(got) or "—"

    for pid, p in library_rows(run):
        name = p["meta"]["name"]
        if "skipped" in p:
            lines.append(f"| `{name}` | skipped: {p['skipped']} |" + " |" * (len(cols) - 2))
            continue
        lobe = p.get("lobe", {})
        paper = pipes.get(f"fragment/paper/{name}", {"meta": {"name": name}})
        gltf = pipes.get(f"fragment/gltf/{name}", {"meta": {"name": name}})
        fixed = name == "empty"
        cells = [f"`{name}`",
                 "(fixed cost)" if fixed else fmt(lobe.get("valu")),
                 "—" if fixed else trans_words(lobe.get("trans")),
                 f"{p['issue_cycles']} (whole kernel)" if fixed else fmt(lobe.get("issue_cycles")),
                 "—" if fixed else fmt(lobe.get("ratio_to_pow")),
                 f"{p.get('aco_inverse_throughput')} (whole kernel)" if fixed else fmt(lobe.get("aco_inverse_throughput")),
                 "—" if fixed else fmt(lobe.get("aco_ratio_to_pow")),
                 f"{p['valu']} / {p['salu']}", f"{p.get('vgprs')} / {p.get('sgprs')}", str(p.get("scratch_bytes")),
                 fmt(p.get("waves_per_simd"), "{}"), ps(paper), ps(gltf), ps_regs(paper, gltf)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def formulation_table(runs):
    """The benchmark's other formulations and probes, every family side by side: issue cycles per evaluation and the
    ratio to pow."""
    names = []
    for run in runs:
        for pid, p in run["pipelines"].items():
            if pid.startswith("kernel/") and (p["meta"].get("same_function_as") or p["meta"].get("probe")):
                if pid not in names:
                    names.append(pid)
    cols = ["kernel", "a formulation of"] + [f"{r['family']}: cycles / eval, ÷ pow" for r in runs]
    lines = ["| " + " | ".join(cols) + " |", "|---|---|" + "---:|" * len(runs)]
    for pid in names:
        first = next(r["pipelines"][pid] for r in runs if pid in r["pipelines"])
        of = first["meta"].get("same_function_as") or ""
        spells = (f"probe of {of}" if of else "probe") if is_probe(first["meta"]) else of
        cells = [f"`{pid.split('/', 1)[1]}`", spells]
        for r in runs:
            lobe = r["pipelines"].get(pid, {}).get("lobe")
            cells.append("—" if not lobe else f"{lobe['issue_cycles']:.2f}, {fmt(lobe.get('ratio_to_pow'))}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def survey_lines(data):
    out = []
    for s in data.get("surveys", []):
        ok = [f for f, r in s["families"].items() if r["status"] == "ok"]
        bad = [f"`{f}` ({r['detail']})" for f, r in s["families"].items() if r["status"] != "ok"]
        out.append(f"Families tried with {s['mesa']}: compile: {', '.join(f'`{f}`' for f in ok) or 'none'}; "
                   f"abort: {', '.join(bad) or 'none'}.")
    return out


def markdown(data):
    runs = data["runs"]
    parts = []
    for mesa in sorted({r["mesa"] for r in runs}):
        group = [r for r in runs if r["mesa"] == mesa]
        group.sort(key=lambda r: (r["family"] != "navi21", r["family"] != "vega10", r["family"]))
        parts += [run_table(r) for r in group]
        parts.append(f"Formulations and probes ({mesa}): the lobe's issue cycles per evaluation and the ratio to pow's."
                     "\n\n" + formulation_table(group))
    parts += survey_lines(data)
    parts.append("Per evaluation: (kernel − `empty`) / ITERATIONS (64), so work the compiler hoists out of the loop "
                 "(the blocks `f_comb_fit` and `f_comb_minimax_pp` derive from the uniform n) is shared by all 64. "
                 "PS: the renderer's pixel shader (`shade.frag`), the model's pipeline minus the no-specular one of "
                 "the same shading mode: the specular term once, inside the light loop (the baseline also drops the "
                 "half vector, N·H and the specular colour arithmetic). Issue cycles: VALU instructions, the "
                 "transcendentals and 32-bit integer multiplies counted 4 (quarter rate). Generated by "
                 "`tools/radv_isa.py table` from `report/data/radv_isa.json`.")
    return "\n\n".join(parts)


def table_mode(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--check"):
        raise Refused("usage: radv_isa.py table JSON DOC [--check]")
    try:
        block = markdown(load(argv[0]))
        same = update_block(argv[1], BLOCK, block, check=len(argv) == 3)
    except BadInput as e:
        raise Refused(str(e))
    except (OSError, ValueError, KeyError, TypeError, AttributeError, StopIteration) as e:
        raise Refused(f"{e.__class__.__name__}: {e}")
    if not same:
        print(f"{PROG}: {argv[1]}'s {BLOCK} block differs from {argv[0]} (run without --check)", file=sys.stderr)
        return 1
    return 0


# ---------------------------------------------------------------------------------------------------- plot


def pareto_front(points):
    front = []
    for name, cost, err in points:
        if not any(c <= cost and e <= err and (c < cost or e < err) for n2, c, e in points if n2 != name):
            front.append(name)
    return front


def max_abs_errors(conform_path, band):
    """{variant: max |F - cos^n|} over the conformance run's n band `band` ("[32, 100)"), or over every band
    ("all")."""
    data = json.loads(pathlib.Path(conform_path).read_text())
    out = {}
    for v in data.get("variants", []):
        bands = [b for b in v.get("approximation_error") or [] if band == "all" or b["band"] == band]
        if bands:
            out[v["name"]] = max(b["max_abs"] for b in bands)
    if not out:
        raise ValueError(f"{conform_path}: no variant has an approximation error for n band {band}")
    return out


def plot_mode(a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    data = load(a.json_path)
    errors = max_abs_errors(a.conform, a.band)
    out_dir = pathlib.Path(a.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for run in data["runs"]:
        # The cheapest spelling of each function (formulations share its error), as report.py's Pareto plots do;
        # the blocks computed in the shader are left out (hoisted out of the kernel's loop, so the row times the
        # lobe without them), and so are the probes and the BRDFs (no error against cos^n).
        best = {}
        for pid, p in run["pipelines"].items():
            m = p.get("meta", {})
            if not pid.startswith("kernel/") or "lobe" not in p or is_probe(m) or m.get("brdf"):
                continue
            if m.get("block_in_shader") or m["name"] == "empty":
                continue
            fn = m.get("same_function_as") or m["name"]
            if fn not in errors:
                continue
            cyc = max(p["lobe"]["issue_cycles"], 0.1)
            if fn not in best or cyc < best[fn][1]:
                best[fn] = (m.get("label") or fn, cyc)
        pts = [(fn, c, max(errors[fn], 1e-7)) for fn, (_, c) in best.items()]
        front = set(pareto_front(pts))
        fig, ax = plt.subplots(figsize=(7.5, 5))
        for i, (fn, cost, err) in enumerate(sorted(pts, key=lambda p: (p[2], p[1]))):
            on = fn in front
            ax.scatter(cost, err, s=70 if on else 35, color="tab:red" if on else "tab:gray", zorder=3,
                       edgecolor="black" if on else "none")
            ax.annotate(best[fn][0], (cost, err), textcoords="offset points", xytext=(6, 4) if i % 2 == 0 else (6, -10),
                        fontsize=8)
        fr = sorted((p for p in pts if p[0] in front), key=lambda p: p[1])
        ax.plot([p[1] for p in fr], [p[2] for p in fr], color="tab:red", lw=1, ls="--", label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("predicted issue cycles per evaluation (VALU, transcendentals x4; lobe minus empty kernel)")
        span = "n in [1, 10000]" if a.band == "all" else f"n in {a.band}"
        ax.set_ylabel(f"max |F - cos^n| on the GPU, {span} (conformance; log)")
        ax.set_title(f"RADV/ACO {run['family']} ({run['architecture']}, {run['mesa']}): predicted cost against error")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="upper right")
        fig.tight_layout()
        path = out_dir / f"radv_isa_pareto_{run['family']}.png"
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=150, format="png")
        plt.close(fig)
        written.append(str(path))
        print(f"{path}: Pareto front {', '.join(sorted(front))}")
    return 0


# ---------------------------------------------------------------------------------------------------- modes


def print_summary(run):
    print(run_table(run))
    print()


def run_mode(a):
    check_environment(a.fcomb, a.icd)
    runs, aborted = [], {}
    for family in a.family or DEFAULT_FAMILIES:
        run, why = run_family(a.fcomb, family, a.icd, a.iterations, a.raw_dir)
        if run is None:
            aborted[family] = why
            print(f"{PROG}: {family}: aborts on this Mesa ({why})")
            continue
        runs.append(run)
        print_summary(run)
    if not runs:
        raise Skipped("no RADV null device could be made here (" + "; ".join(f"{f}: {w}" for f, w in aborted.items())
                      + ")")
    if a.json:
        save(a.json, runs=runs)
    return report_moves(runs, a.against) if a.against else 0


def survey_mode(a):
    """Every pipeline on each family, without the dump (so quicker): which families compile them all, which abort."""
    check_environment(a.fcomb, a.icd)
    families = {}
    mesa = None
    with tempfile.TemporaryDirectory(prefix="fcomb-radv-survey-") as work:
        for family in a.family or SURVEY_FAMILIES:
            rc, _, err, listing = run_isa(a.fcomb, family, a.icd, work, dump=False)
            if rc == 0 and listing is not None:
                mesa = mesa_version(listing.get("driver_info"))
                pipes = listing["pipelines"]
                skipped = sorted({p["skipped"] for p in pipes if p.get("skipped")})
                built = sum(1 for p in pipes if not p.get("skipped"))
                detail = f"{listing.get('device')}: {built} of {len(pipes)} pipelines" + (
                    f" ({len(pipes) - built} skipped: {'; '.join(skipped)})" if skipped else "")
                families[family] = {"status": "ok", "detail": detail}
            else:
                families[family] = {"status": "abort", "detail": abort_reason(rc, err)}
            print(f"{family}: {families[family]['status']} ({families[family]['detail']})")
    if mesa is None:
        raise Skipped("no family gave a RADV null device here")
    if a.json:
        save(a.json, survey={"mesa": mesa, "families": families})
    return 0


def costs_mode(a):
    """The predicted lobe costs of one family in the shape `fcomb bench --json` writes, for --costs."""
    if not a.family or len(a.family) != 1 or not a.out:
        raise Refused("costs needs one --family and --out")
    data = load(a.target)
    run = next((r for r in data["runs"] if r["family"] == a.family[0]), None)
    if run is None:
        raise Refused(f"{a.target} has no run of {a.family[0]} (it has {', '.join(r['family'] for r in data['runs'])})")
    kernels = []
    for pid, p in sorted(run["pipelines"].items()):
        prefix, _, name = pid.rpartition("/")
        ratio = p.get("lobe", {}).get("ratio_to_pow")
        if prefix == "kernel" and name != "empty" and ratio is not None:
            kernels.append({"name": name, "ratio_to_pow": {"median": ratio, "p25": ratio, "p75": ratio, "count": 1}})
    costs = {"device": f"{run['device']} (predicted: RADV/ACO issue cycles, no GPU)", "driver": run["mesa"],
             "predicted_from": "tools/radv_isa.py costs: each kernel's lobe issue cycles / pow's (docs/gpu-isa.md)",
             "throughput": [{"distribution": "coherent", "shininess": 80, "kernels": kernels}]}
    write_atomically(a.out, json.dumps(costs, indent=1) + "\n")
    print(f"{a.out}: {len(kernels)} predicted kernel costs for {run['family']} ({run['mesa']})")
    if a.measured:
        # Prediction against measurement (tools/device-check.sh on a lent AMD GPU): the kernels both have.
        bench = load_json(a.measured)
        measured = {k["name"]: k["ratio_to_pow"]["median"] for t in bench.get("throughput", [])
                    if t.get("distribution") == "coherent" for k in t.get("kernels", [])}
        both = [k for k in kernels if k["name"] in measured and k["name"] != "blinn_phong"]
        if not both:
            raise Refused(f"{a.measured} has no coherent throughput kernels in common with the prediction")
        print(f"| kernel | predicted / pow ({run['family']}) | measured / pow ({bench.get('device')}) | "
              "measured / predicted |")
        print("|---|---|---|---|")
        for k in both:
            p, m = k["ratio_to_pow"]["median"], measured[k["name"]]
            print(f"| {k['name']} | {p:.2f} | {m:.2f} | {m / p:.2f} |" if p else f"| {k['name']} | 0 | {m:.2f} | - |")
    return 0


def main():
    argv = sys.argv[1:]
    try:
        if argv and argv[0] == "table":
            return table_mode(argv[1:])
        if argv and argv[0] == "compare":
            if len(argv) != 3:
                raise Refused("usage: radv_isa.py compare NEW_JSON COMMITTED_JSON")
            try:
                runs = load(argv[1])["runs"]
            except (OSError, ValueError, KeyError) as e:
                raise Refused(f"{argv[1]}: {e}")
            return report_moves(runs, argv[2])
        ap = argparse.ArgumentParser(prog="radv_isa.py", description=__doc__.splitlines()[0])
        ap.add_argument("mode", choices=["run", "survey", "plot", "costs"])
        ap.add_argument("target", help="run, survey: the fcomb or fcomb-core binary; plot, costs: the radv_isa JSON")
        ap.add_argument("--family", action="append", help="RADV_FORCE_FAMILY value (repeatable)")
        ap.add_argument("--json", help="run, survey: write the results into this file")
        ap.add_argument("--against", help="run: committed results to compare the counts with")
        ap.add_argument("--raw-dir", help="run: keep each family's stderr here")
        ap.add_argument("--iterations", type=int, default=64, help="run: the kernels' ITERATIONS (default 64)")
        ap.add_argument("--icd", default=DEFAULT_ICD, help=f"the RADV ICD manifest (default {DEFAULT_ICD})")
        ap.add_argument("--conform", help="plot: the conformance JSON (report/data/conform.json)")
        ap.add_argument("--out", help="plot: the folder for the plots; costs: the costs file")
        ap.add_argument("--measured", help="costs: a `fcomb bench --json` file of that GPU, printed beside the prediction")
        ap.add_argument("--band", default="[32, 100)",
                        help="plot: the conformance n band whose error is plotted, or all (default [32, 100), the "
                             "README speed table's)")
        try:
            a = ap.parse_args(argv)
        except SystemExit as e:
            return 2 if e.code else 0
        if a.mode == "plot":
            if not a.conform or not a.out:
                raise Refused("plot needs --conform and --out")
            a.json_path = a.target
            try:
                return plot_mode(a)
            except (OSError, ValueError, KeyError, TypeError) as e:
                raise Refused(f"{e.__class__.__name__}: {e}")
        if a.mode == "costs":
            try:
                return costs_mode(a)
            except BadInput as e:
                raise Refused(str(e))
            except (OSError, ValueError, KeyError, TypeError) as e:
                raise Refused(f"{e.__class__.__name__}: {e}")
        a.fcomb = a.target
        if a.mode == "survey":
            return survey_mode(a)
        if a.iterations < 4 or a.iterations % 4:
            raise Refused("--iterations must be a positive multiple of 4")
        return run_mode(a)
    except Refused as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except Skipped as e:
        print(f"{PROG}: skipped: {e}")
        return SKIP


if __name__ == "__main__":
    sys.exit(main())
