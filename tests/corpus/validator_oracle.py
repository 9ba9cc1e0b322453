#!/usr/bin/env python3
"""The Khronos glTF-Validator as an oracle for fcomb's scene loader (issue 13).

    validator_oracle.py FCOMB MAKE_CORPUS_PY MAKE_TEST_SCENES ASSETS_DIR README VALIDATOR_PACKAGE_DIR [--break-rule]
                        [--extra GLTF ...]

Runs the validator (npm package gltf-validator, installed by tools/setup.sh into .cache/gltf-validator; never
fetched here) and `fcomb render FILE --width 64 --height 48` over the malformed-scene corpus (make_corpus.py,
generated afresh), the bundled assets (ASSETS_DIR/*.gltf) and the scenes fcomb_make_test_scenes writes. Each file
must fall in one of four classes:
    agree        the validator reports an error and fcomb refuses it (exit 2), or it reports none and fcomb renders
    lenient      the validator reports errors, fcomb renders, and every error code is one a LENIENT rule names
    limit        the validator reports no error, fcomb refuses, and the message matches a LIMITS rule
    DISAGREE     anything else (also any exit but 0 and 2): the test fails
Every rule's key phrase must appear in README.md (the reliability section lists them). Exit 0 when no file
disagrees, 1 otherwise, 77 (ctest SKIP_RETURN_CODE) when node or the package is missing. --break-rule drops one
rule, to show that the test fails when a rule it relies on is missing. --extra adds a scene that someone else wrote
(the shared glTF sample Cube) when the file exists; a missing one is left out and said so.
"""
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Validator ERROR codes fcomb accepts on purpose: (key phrase the README must contain, codes, why).
LENIENT = [
    ("objects no primitive uses are not read", {"ACCESSOR_TOO_LONG"},
     "an accessor nobody uses is never read, so its range is never checked"),
    ("non-unit normals are regenerated", {"ACCESSOR_VECTOR3_NON_UNIT"},
     "NORMAL values of length outside [0.5, 2] are replaced by generated normals, with a warning"),
    ("a texture whose TEXCOORD set the primitive lacks is sampled at (0, 0)", {"MESH_PRIMITIVE_TOO_FEW_TEXCOORDS"},
     "the material still renders, with a warning in the render JSON"),
]
# fcomb's refusals of files the validator passes: (key phrase the README must contain, regex on the error, why).
LIMITS = [
    ("a scene with nothing to draw is refused", r"no triangles to draw",
     "no mesh, only mesh-less or zero-scale nodes, or only points and lines: an empty image hides a broken export"),
    ("index counts must fit the mode", r"not a positive multiple of 3|has no triangle \(needs 3\)",
     "TRIANGLES needs a multiple of 3, strips and fans at least 3 (the validator only warns)"),
    ("schema rules the validator only warns about are enforced", r"\(glTF 2\.0 [\w.]+\.schema\.json\)",
     "unknown enum values: alphaMode, bufferView target, camera and light types"),
    ("the JSON bounds above", r"JSON (nests arrays and objects deeper|holds more) than fcomb's limit",
     "bounded before tinygltf's recursive parse walks it"),
    ("node hierarchies have a depth limit", r"node hierarchy deeper than 256", "recursion bound"),
    ("files outside the scene's folder are refused", r"outside the scene's folder", "no URI escapes the folder"),
    ("a .gltf buffer needs a uri", r"'uri' is missing from non binary glTF file buffer", "no data to read"),
    ("a newer minVersion or an unknown extensionsRequired is refused",
     r"fcomb implements glTF 2\.0|which fcomb does not implement", "the spec: such an asset cannot be loaded right"),
    ("extras.fcomb is checked", r"extras\.fcomb", "fcomb's own material data: shininess > 0, a known model"),
    ("world transforms must stay finite", r"world transform is not finite", "float overflow of node products"),
    ("zero-filled accessors are at most 2^20 elements", r"limit for zero-filled accessors",
     "an accessor without a bufferView is allocated from a few bytes of JSON"),
    ("texture transforms are bounded", r"the bound is fcomb's, the matrix is float32",
     "KHR_texture_transform offset, scale and rotation within 1e6: the composed matrix is float32 on the GPU"),
    ("symbolic links are not followed", r"is a symbolic link \(links are not followed",
     "the folder is opened component by component with O_NOFOLLOW: no link can lead out of it"),
    ("images are checked whole", r"truncated (JPEG|PNG)|after the (PNG|JPEG)'s|header claims [0-9]+x[0-9]+, but|"
     r"arithmetic-coded JPEG|JPEG that does not end|PNG palette index [0-9]+ past",
     "the validator reads an image's header only"),
    ("non-base64 data URIs", r"not base64", "tinygltf's decoder stops at the first other character"),
    ("a .glb has at most 64 chunks", r"more than 64 chunks", "the chunk headers are walked before the file is read"),
    ("every listed image must be read", r"image [0-9]+ .*could not be read",
     "used or not, as a corrupt unused image always was (tinygltf decodes every image)"),
]


def sh(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def validate_all(package, files):
    """{file: report}; a file that crashes the validator (deep nesting overflows its stack) counts as an error."""
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "validate_gltf.js")
    out, todo = {}, list(files)
    while todo:
        r = sh(["node", script, package] + todo, timeout=600)
        for line in r.stdout.splitlines():
            rep = json.loads(line)
            out[rep["file"]] = rep
        todo = [f for f in todo if f not in out]
        if todo and r.returncode == 0:
            raise SystemExit("validator_oracle: node printed no report for %s" % todo[0])
        if todo:  # the first unreported file crashed node
            out[todo[0]] = {"file": todo[0], "errors": 1, "codes": ["VALIDATOR_CRASH"]}
            todo = todo[1:]
    return out


def render(fcomb, scene, tmp):
    out = os.path.join(tmp, "render.png")
    try:
        r = sh([fcomb, "render", scene, "--out", out, "--width", "64", "--height", "48"], timeout=60)
    except subprocess.TimeoutExpired:
        return 124, "timed out"
    if os.path.exists(out):
        os.remove(out)
    lines = r.stderr.strip().splitlines()
    return r.returncode, lines[-1] if lines else ""


def classify(report, rc, message, lenient, limits):
    if rc not in (0, 2):
        return "DISAGREE", "fcomb exit %d: %s" % (rc, message)
    codes = set(report["codes"])
    if report["errors"] > 0 and rc == 2:
        return "agree", "refused (" + ", ".join(sorted(codes)) + ")"
    if report["errors"] == 0 and rc == 0:
        return "agree", "renders"
    if rc == 0:
        left = set(codes)
        used = []
        for key, rule_codes, _ in lenient:
            if left & rule_codes:
                used.append(key)
                left -= rule_codes
        if not left:
            return "lenient", "; ".join(used) + " (" + ", ".join(sorted(codes)) + ")"
        return "DISAGREE", "validator errors %s, fcomb renders" % ", ".join(sorted(left))
    for key, pattern, _ in limits:
        if re.search(pattern, message):
            return "limit", key
    return "DISAGREE", "validator passes it, fcomb refuses: " + message


def self_test():
    """The classifier on made-up results, so that a rule that cannot fail is caught without node or a device."""
    err = lambda *codes: {"errors": len(codes), "codes": list(codes)}
    cases = [
        (err("MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT"), 2, "bad", "agree"),
        (err(), 0, "", "agree"),
        (err("ACCESSOR_TOO_LONG"), 0, "", "lenient"),
        (err("ACCESSOR_TOO_LONG", "ACCESSOR_INDEX_OOB"), 0, "", "DISAGREE"),  # one code no rule covers
        (err("ACCESSOR_INDEX_OOB"), 0, "", "DISAGREE"),
        (err(), 2, "fcomb: error: s.gltf: the scene has no triangles to draw", "limit"),
        (err(), 2, "fcomb: error: s.gltf: accessor 0 is sparse (not supported)", "DISAGREE"),
        (err(), 1, "check failed", "DISAGREE"),
        (err("ACCESSOR_INDEX_OOB"), 139, "", "DISAGREE"),  # a crash never agrees
    ]
    bad = 0
    for report, rc, message, want in cases:
        got = classify(report, rc, message, LENIENT, LIMITS)[0]
        if got != want:
            print("FAIL: %s, exit %d, %r: %s, want %s" % (report["codes"], rc, message, got, want))
            bad += 1
    print("validator_oracle --self-test: %d of %d cases right" % (len(cases) - bad, len(cases)))
    return 1 if bad else 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    args = [a for a in argv if a != "--break-rule"]
    extra = []
    while "--extra" in args:
        i = args.index("--extra")
        if i + 1 >= len(args):
            print("validator_oracle: --extra needs a file", file=sys.stderr)
            return 2
        extra.append(args[i + 1])
        del args[i : i + 2]
    if len(args) != 6:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    fcomb, make_corpus, make_scenes, assets, readme, package = args
    if shutil.which("node") is None or not os.path.isfile(os.path.join(package, "package.json")):
        print("validator_oracle: SKIP: node or the gltf-validator package (%s) is missing; tools/setup.sh installs it"
              % package)
        return 77
    lenient, limits = list(LENIENT), list(LIMITS)
    if "--break-rule" in argv:
        lenient = lenient[1:]
    text = " ".join(open(readme, encoding="utf-8").read().split())  # phrases may wrap across lines
    missing = [r[0] for r in LENIENT + LIMITS if r[0] not in text]
    if missing:
        print("FAIL: README.md does not list these rules: %s" % "; ".join(missing))
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        if sh([sys.executable, make_corpus, os.path.join(tmp, "corpus")]).returncode != 0:
            print("FAIL: make_corpus.py")
            return 1
        if sh([make_scenes, os.path.join(tmp, "scenes")]).returncode != 0:
            print("FAIL: make_test_scenes")
            return 1
        files = sorted(glob.glob(os.path.join(tmp, "corpus", "scenes", "*.gl*")))
        files += sorted(glob.glob(os.path.join(tmp, "scenes", "*.gl*")))
        files += sorted(glob.glob(os.path.join(assets, "*.gltf")))
        for e in extra:
            if os.path.isfile(e):
                files.append(os.path.abspath(e))
            else:
                print("validator_oracle: %s is not present: left out" % e)
        reports = validate_all(package, files)
        counts = {"agree": 0, "lenient": 0, "limit": 0, "DISAGREE": 0}
        for f in files:
            rc, message = render(fcomb, f, tmp)
            verdict, why = classify(reports[f], rc, message, lenient, limits)
            counts[verdict] += 1
            name = os.path.relpath(f, tmp) if f.startswith(tmp) else os.path.basename(f)
            print("%-8s %s: %s" % (verdict, name, why))
    total = len(files)
    print("validator_oracle: %d/%d files agree (validator error <-> fcomb refuses), %d accepted by a listed lenient "
          "rule, %d refused by a listed limit, %d disagree" % (counts["agree"], total, counts["lenient"],
                                                               counts["limit"], counts["DISAGREE"]))
    return 0 if counts["DISAGREE"] == 0 and total > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
