#!/usr/bin/env python3
"""fcomb export-brdf writes files Disney's BRDF Explorer loads: the format rules of
shared/notes/brdf-explorer-and-assets.md (section 1) and GLSL that compiles the way the Explorer compiles it.

usage: check_brdf.py FCOMB GLSLANG_VALIDATOR

Format: line 1 is `analytic` (no BOM, nothing before it); outside sections only blank and `#` lines; sections
`::begin NAME` ... `::end NAME`, not nested, each closed with its own name, only `parameters` and `shader`, each
once; parameters are `float NAME MIN MAX DEFAULT` (MIN <= DEFAULT <= MAX), `bool NAME 0|1` or `color NAME R G B`;
no name clashes with the template's uniforms; no shader line starts with `#` (the loader drops it); the shader
defines `vec3 BRDF( vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y )` and redefines no built-in.
Compile: uniforms injected as the Explorer does (float, then bool, then color as vec3), into a `#version 410`
core fragment shader and vertex shader (the Explorer compiles the code into both), once more as Vulkan GLSL
450 with the parameters in an anonymous std140 block (bare names kept) into SPIR-V, and as GLSL ES 3.10, which
has no implicit int-to-float conversion (so the code writes float literals where floats are meant).
The command line: bad model, bad slider range -> exit 2 with a one-line message and no file written.
Sources (--source, --connect-source): the paper's sources write their own files (fcomb_<model>_<source>.brdf), for
the models that have them, with the slider in the formulas' range [5, 256]; their shaders carry other constants
than exact's (the power-of-two fits, the printed junction formulas) and pass the same format and compile checks;
a model without the source, an unknown source, or a slider past 256 -> exit 2.
"""
import os
import re
import subprocess
import sys
import tempfile

MODELS = ["f_kv", "f_kub", "f_kub2", "f_comb", "f_comb_minimax"]
TEMPLATE_UNIFORMS = {"brightness", "gamma", "exposure", "incidentVector", "incidentTheta", "incidentPhi",
                     "useLogPlot", "useNDotL", "useThetaHSquared"}
BUILTINS = {"reflect", "refract", "smoothstep", "normalize", "dot", "pow", "exp", "max", "min", "clamp", "mix",
            "abs", "sqrt", "length", "cross", "step", "sign"}
BRDF_SIGNATURE = re.compile(r"vec3\s+BRDF\s*\(\s*vec3\s+L\s*,\s*vec3\s+V\s*,\s*vec3\s+N\s*,\s*vec3\s+X\s*,\s*vec3\s+Y\s*\)")
FLOAT_LITERAL = re.compile(r"(?<![\w.])\d+\.\d*(?:e[-+]?\d+)?|(?<![\w.])\d+e[-+]?\d+")
FUNCTION_DEF = re.compile(r"^\s*(?:float|vec[234]|bool|int|void|FcombBxLobe)\s+(\w+)\s*\(", re.M)

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def is_number(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


def check_format(path):
    """Returns (parameters [(type, name, values)], shader text) after checking the rules."""
    name = os.path.basename(path)
    raw = open(path, "rb").read()
    if raw.startswith(b"\xef\xbb\xbf"):
        fail(f"{name}: starts with a BOM")
    lines = raw.decode("utf-8").split("\n")
    if lines[0].split(" ")[0] != "analytic":
        fail(f"{name}: line 1 is {lines[0]!r}, not 'analytic'")
    section, seen, params, shader = None, [], [], []
    for no, line in enumerate(lines[1:], start=2):
        stripped = line.strip()
        if stripped.startswith("::begin"):
            parts = stripped.split()
            if section is not None:
                fail(f"{name}:{no}: ::begin inside section {section}")
            if len(parts) != 2 or parts[1] not in ("parameters", "shader"):
                fail(f"{name}:{no}: unknown section {stripped!r}")
            section = parts[1] if len(parts) > 1 else "?"
            if section in seen:
                fail(f"{name}:{no}: section {section} twice")
            seen.append(section)
            continue
        if stripped.startswith("::end"):
            parts = stripped.split()
            if section is None or len(parts) != 2 or parts[1] != section:
                fail(f"{name}:{no}: {stripped!r} does not close {section}")
            section = None
            continue
        if section == "shader":
            if stripped.startswith("#"):
                fail(f"{name}:{no}: shader line starts with '#' (the loader drops it): {stripped!r}")
            shader.append(line)
            continue
        if not stripped or stripped.startswith("#"):
            continue
        if section != "parameters":
            fail(f"{name}:{no}: text outside a section: {stripped!r}")
            continue
        tok = stripped.split()
        kind = tok[0]
        if kind == "float":
            if len(tok) < 5 or not all(is_number(t) for t in tok[2:5]):
                fail(f"{name}:{no}: float needs NAME MIN MAX DEFAULT: {stripped!r}")
                continue
            lo, hi, default = (float(t) for t in tok[2:5])
            if not lo <= default <= hi:
                fail(f"{name}:{no}: default outside [min, max]: {stripped!r}")
        elif kind == "bool":
            if len(tok) < 3 or tok[2] not in ("0", "1"):
                fail(f"{name}:{no}: bool needs NAME 0|1: {stripped!r}")
        elif kind == "color":
            if len(tok) < 5 or not all(is_number(t) and 0.0 <= float(t) <= 1.0 for t in tok[2:5]):
                fail(f"{name}:{no}: color needs NAME R G B in [0, 1]: {stripped!r}")
        else:
            fail(f"{name}:{no}: parameter type {kind!r} rejects the whole file")
            continue
        if tok[1] in TEMPLATE_UNIFORMS:
            fail(f"{name}:{no}: parameter {tok[1]} clashes with a template uniform")
        params.append((kind, tok[1], tok[2:]))
    if section is not None:
        fail(f"{name}: section {section} not closed")
    if seen != ["parameters", "shader"]:
        fail(f"{name}: sections {seen}, want parameters then shader")
    text = "\n".join(shader)
    if not BRDF_SIGNATURE.search(text):
        fail(f"{name}: no vec3 BRDF( vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y )")
    for fn in FUNCTION_DEF.findall(text):
        if fn in BUILTINS:
            fail(f"{name}: redefines the built-in {fn} (fails on Vulkan targets)")
    return params, text


def n_slider(params):
    for kind, pname, values in params:
        if kind == "float" and pname == "n":
            return [float(v) for v in values[:3]]
    return None


def compile_glsl(glslang, path, vulkan):
    args = [glslang] + (["-V", "-o", path + ".spv"] if vulkan else []) + [path]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{os.path.basename(path)} does not compile:\n{r.stdout}{r.stderr}")


def check_compiles(glslang, tmp, model, params, shader):
    glsl_type = {"float": "float", "bool": "bool", "color": "vec3"}
    loose = "".join(f"uniform {glsl_type[k]} {n};\n" for t in ("float", "bool", "color")
                    for k, n, _ in params if k == t)
    call = ("BRDF(normalize(vec3(0.3, 0.2, 1.0)), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), "
            "vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0))")
    frag = f"#version 410\n{loose}\n{shader}\nout vec4 fragColor;\nvoid main() {{ fragColor = vec4({call}, 1.0); }}\n"
    vert = (f"#version 410\n{loose}\n{shader}\nin vec3 position;\nout vec3 lit;\n"
            f"void main() {{ lit = {call}; gl_Position = vec4(position, 1.0); }}\n")
    block = "".join(f"    {glsl_type[k]} {n};\n" for t in ("float", "bool", "color") for k, n, _ in params if k == t)
    vk = (f"#version 450\nlayout(std140, binding = 0) uniform BrdfExplorerParameters {{\n{block}}};\n{shader}\n"
          f"layout(location = 0) out vec4 fragColor;\nvoid main() {{ fragColor = vec4({call}, 1.0); }}\n")
    # GLSL ES has no implicit int -> float conversion: compiling there proves the code writes float literals where
    # floats are meant (some desktop drivers reject int literals in float context, wdas/brdf PR #6).
    es = (f"#version 310 es\nprecision highp float;\nprecision highp int;\n{loose}\n{shader}\n"
          f"layout(location = 0) out vec4 fragColor;\nvoid main() {{ fragColor = vec4({call}, 1.0); }}\n")
    for suffix, text, vulkan in (("410.frag", frag, False), ("410.vert", vert, False), ("vk450.frag", vk, True),
                                 ("es310.frag", es, False)):
        path = os.path.join(tmp, f"{model}.{suffix}")
        with open(path, "w") as f:
            f.write(text)
        compile_glsl(glslang, path, vulkan)


def run(fcomb, *args):
    return subprocess.run([fcomb, "export-brdf", *args], capture_output=True, text=True)


def constants(shader):
    """The float literals of a shader, outside comments."""
    code = "\n".join(line.split("//")[0] for line in shader.split("\n"))
    return set(FLOAT_LITERAL.findall(code))


def check_sources(fcomb, glslang, tmp, exact_dir):
    exact = {m: check_format(os.path.join(exact_dir, f"fcomb_{m}.brdf"))[1] for m in MODELS}
    paper, wide, minimax = [5.0, 256.0, 80.0], [1.0, 1000.0, 80.0], [5.0, 1000.0, 80.0]
    # (source, connect source) -> {file: (model, text its shader must hold, n slider)}
    cases = {
        ("paper_fit", None): {"fcomb_f_kub2_paper_fit.brdf": ("f_kub2", "fcomb_bx_fit_poly", paper),
                              "fcomb_f_comb_paper_fit.brdf": ("f_comb", "fcomb_bx_connect_paper", paper)},
        ("paper_closed_form", None): {
            "fcomb_f_kub_paper_closed_form.brdf": ("f_kub", "printed closed form", wide),
            "fcomb_f_kub2_paper_closed_form.brdf": ("f_kub2", "printed closed form", wide),
            "fcomb_f_comb_paper_closed_form.brdf": ("f_comb", "8453383423744.0", paper)},
        ("paper_fit", "exact"): {
            "fcomb_f_kub2_paper_fit.brdf": ("f_kub2", "fcomb_bx_fit_poly", paper),
            "fcomb_f_comb_paper_fit_connect_exact.brdf": ("f_comb", "fcomb_bx_connect(b, n, u_tail)", paper)},
        # A junction source changes F_COMB only.
        ("exact", "paper_simplified"): {
            **{f"fcomb_{m}.brdf": (m, "BRDF", minimax if m == "f_comb_minimax" else wide)
               for m in MODELS if m != "f_comb"},
            "fcomb_f_comb_connect_paper_simplified.brdf": ("f_comb", "1.0 / 1048576.0", paper)},
    }
    for (source, connect), want in cases.items():
        d = os.path.join(tmp, f"src_{source}_{connect}")
        args = ["--out", d, "--source", source] + (["--connect-source", connect] if connect else [])
        r = run(fcomb, *args)
        if r.returncode != 0:
            fail(f"export-brdf {' '.join(args[2:])}: exit {r.returncode}: {r.stderr}")
            continue
        files = sorted(os.listdir(d))
        if files != sorted(want):
            fail(f"export-brdf {' '.join(args[2:])} wrote {files}, want {sorted(want)}")
        for name, (model, needle, slider) in want.items():
            path = os.path.join(d, name)
            if not os.path.exists(path):
                continue
            params, shader = check_format(path)
            check_compiles(glslang, tmp, name[:-5], params, shader)
            if needle not in shader:
                fail(f"{name}: shader lacks {needle!r}")
            if n_slider(params) != slider:
                fail(f"{name}: n slider {n_slider(params)}, want {slider}")
            if name == f"fcomb_{model}.brdf":
                if shader != exact[model]:
                    fail(f"{name}: --connect-source changed a model without a junction")
            elif model in ("f_kub", "f_kub2") and source == "paper_closed_form":
                # The printed closed form is the exact solve written out: the same constants, another comment.
                if constants(shader) != constants(exact[model]) or shader == exact[model]:
                    fail(f"{name}: want exact's constants under another comment")
            elif not constants(shader) - constants(exact[model]):
                fail(f"{name}: no constant that exact's shader lacks")
    # Bad sources: exit 2, one line, nothing written.
    for args in (["--model", "f_kv", "--source", "paper_fit"], ["--model", "f_kub", "--source", "paper_fit"],
                 ["--model", "f_comb_minimax", "--source", "paper_closed_form"], ["--source", "guess"],
                 ["--connect-source", "nope"], ["--source", "paper_fit", "--n-max", "300"],
                 ["--model", "f_comb", "--connect-source", "paper_precise", "--n-default", "2"]):
        bad = os.path.join(tmp, "bad_source")
        r = run(fcomb, "--out", bad, *args)
        lines = r.stderr.strip().splitlines()
        if r.returncode != 2 or len(lines) != 1:
            fail(f"export-brdf {' '.join(args)}: exit {r.returncode}, stderr {r.stderr!r}; want 2 and one line")
        if os.path.exists(bad):
            fail(f"export-brdf {' '.join(args)} wrote {bad}")


def main():
    fcomb, glslang = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "brdf")
        r = run(fcomb, "--out", out)
        if r.returncode != 0:
            fail(f"export-brdf failed ({r.returncode}): {r.stderr}")
            return 1
        files = sorted(os.listdir(out))
        want = sorted(f"fcomb_{m}.brdf" for m in MODELS)
        if files != want:
            fail(f"export-brdf wrote {files}, want {want}")
        for model in MODELS:
            path = os.path.join(out, f"fcomb_{model}.brdf")
            if not os.path.exists(path):
                continue
            params, shader = check_format(path)
            slider = n_slider(params)
            want_slider = [5.0 if model == "f_comb_minimax" else 1.0, 1000.0, 80.0]
            if slider != want_slider:
                fail(f"{model}: n slider {slider}, want {want_slider}")
            check_compiles(glslang, tmp, model, params, shader)

        # One model, other slider: the same shader, the slider as asked.
        one = os.path.join(tmp, "one")
        r = run(fcomb, "--out", one, "--model", "f_comb", "--n-max", "256", "--n-default", "32")
        if r.returncode != 0 or os.listdir(one) != ["fcomb_f_comb.brdf"]:
            fail(f"export-brdf --model f_comb: exit {r.returncode}, files {os.listdir(one) if os.path.isdir(one) else None}")
        else:
            params, shader = check_format(os.path.join(one, "fcomb_f_comb.brdf"))
            if n_slider(params) != [1.0, 256.0, 32.0]:
                fail(f"--n-max 256 --n-default 32 gave slider {n_slider(params)}")
            _, shader_all = check_format(os.path.join(out, "fcomb_f_comb.brdf"))
            if shader != shader_all:
                fail("the shader depends on the slider options")

        # Bad input: exit 2, one line on stderr, nothing written.
        for args in (["--model", "phong"], ["--model", "f_cube"], ["--n-max", "20000"], ["--n-max", "1"],
                     ["--n-default", "0"], ["--n-default", "2000"], ["--model", "f_comb_minimax", "--n-default", "2"]):
            bad = os.path.join(tmp, "bad")
            r = run(fcomb, "--out", bad, *args)
            lines = r.stderr.strip().splitlines()
            if r.returncode != 2 or len(lines) != 1:
                fail(f"export-brdf {' '.join(args)}: exit {r.returncode}, stderr {r.stderr!r}; want 2 and one line")
            if os.path.exists(bad):
                fail(f"export-brdf {' '.join(args)} wrote {bad}")
        r = subprocess.run([fcomb, "export-brdf"], capture_output=True, text=True)
        if r.returncode != 2:
            fail(f"export-brdf without --out: exit {r.returncode}, want 2")
        check_sources(fcomb, glslang, tmp, out)

    print(f"check_brdf: {len(MODELS)} files, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
