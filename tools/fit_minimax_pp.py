#!/usr/bin/env python3
"""Generates the per-pixel minimax F_COMB constants (issue 13): the lobe's coefficients and junction as quadratics
in x = 1/n, two segments (n < 3 and n >= 3), fitted for the smallest max |F - c^n|.

  tools/fit_minimax_pp.py [--fcomb build/fcomb] [--write]

Method (numpy only):
  1. The host's direct minimax fits (`fcomb coeffs --model f_comb_minimax --n N --json`) at 64 n log-spaced in
     [3.1, 10000] (below ~3.05 the direct fit's junction jumps between branches and is not smooth in n). Their
     u_junction is fitted by least squares as a quadratic in x (segment H, n >= 3); their u_tail (cubic in x)
     only bounds the rows of step 2.
  2. With the junction fixed, the head (a1, a2; q(0) = 1 exactly) and the tail cubic (b0..b3) are linear in the
     quadratics' coefficients: Lawson's iteratively reweighted least squares gives the minimax of F - f over a
     (n, u) grid (f = (1 - u/n)^n), head rows on [0, u_j], tail rows on [u_j, u_tail].
  3. Segment L (n in [1, 3)): the direct fits are not smooth there, so the junction is r n (r scanned, written
     as its least-squares quadratic in x) and the tail rows run to u = n; step 2 as above.
  The shader cuts at u_tail = n (c <= 0) with max(p, 0) and no cut at the cubic's first minimum, so for n in about
  [1.87, 3.25] the tail rises again before n (by up to 0.0040; tests/minimax_pp_test.cpp pins it).
  4. A dense check (2000 n log-spaced in [1, 10000], 4000 u each) prints the max error per range.
With --write the constants (rounded to float32) replace the GENERATED blocks (clang-format off in C++) of
shaders/include/fcomb/f_comb_minimax_pp.glsl and host/models/f_comb_minimax_pp_constants.hpp. The bound the
constants meet is pinned by tests/minimax_pp_test.cpp (dense real n, double mirror of the shader).
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

from fcomb_tools import BadInput, replace_source_block

ROOT = pathlib.Path(__file__).resolve().parent.parent
SPLIT = 3.0
DEG = 2


def lobe(u, n):
    return np.clip(1.0 - u / n, 0.0, None) ** n


def direct_fits(fcomb, ns):
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "c.json"
        for n in ns:
            subprocess.run([fcomb, "coeffs", "--model", "f_comb_minimax", "--n", repr(float(n)), "--json", str(path)],
                           check=True, stdout=subprocess.DEVNULL)
            m = json.loads(path.read_text())["models"]["f_comb_minimax"]
            rows.append((float(n), m["u_junction"], m["u_tail"]))
    return np.array(rows)


def vx(x):
    return np.array([1.0, x, x * x])


def lawson(A, b, iterations=400):
    w = np.full(len(b), 1.0 / len(b))
    c = None
    for _ in range(iterations):
        sw = np.sqrt(w)
        c, *_ = np.linalg.lstsq(A * sw[:, None], b * sw, rcond=None)
        r = np.abs(A @ c - b)
        w = w * r + 1e-300
        w /= w.sum()
    return c


def fit_segment(lo, hi, uj_poly, ut_of_n, count=120):
    H, hb, T, tb = [], [], [], []
    for n in np.exp(np.linspace(np.log(lo), np.log(hi), count)):
        x = 1.0 / n
        v = vx(x)
        uj = float(np.polyval(uj_poly[::-1], x))
        ut = ut_of_n(n)
        for u in np.linspace(0.0, uj, 30):
            H.append(np.concatenate([u * v, u * u * v]))
            hb.append(lobe(u, n) - 1.0)
        for u in np.linspace(uj, ut, 50):
            T.append(np.concatenate([v, u * v, u * u * v, u**3 * v]))
            tb.append(lobe(u, n))
    ch = lawson(np.array(H), np.array(hb))
    ct = lawson(np.array(T), np.array(tb))
    # rows: a1, a2, uj, (unused) / b0, b1, b2, b3; columns: x^0, x^1, x^2
    head = np.array([ch[0:3], ch[3:6], uj_poly, [0.0, 0.0, 0.0]])
    tail = np.array([ct[0:3], ct[3:6], ct[6:9], ct[9:12]])
    return head.astype(np.float32).astype(np.float64), tail.astype(np.float32).astype(np.float64)


def shape(n, seg):
    """The shader's formula in double: returns a1, a2, uj, b (4), u_tail."""
    head, tail = seg[0] if n < SPLIT else seg[1]
    x = 1.0 / n
    h = head[:, 0] + x * (head[:, 1] + x * head[:, 2])
    t = tail[:, 0] + x * (tail[:, 1] + x * tail[:, 2])
    return h[0], h[1], h[2], t, n


def max_error(n, seg, nu=4000):
    a1, a2, uj, b, ut = shape(n, seg)
    u = np.concatenate([np.linspace(0.0, n, nu), [uj, np.nextafter(uj, np.inf)]])
    q = 1.0 + u * (a1 + u * a2)
    p = b[0] + u * (b[1] + u * (b[2] + u * b[3]))
    F = np.where(u <= uj, q, np.where(u < ut, np.maximum(p, 0.0), 0.0))
    return float(np.max(np.abs(F - lobe(u, n))))


def literal(v):
    s = f"{np.float32(v).item():.9g}"
    return s if ("e" in s or "." in s) else s + ".0"


def glsl_block(seg):
    out = []
    for name, (head, tail) in zip(("L", "H"), seg):
        for j in range(3):
            out.append(f"const vec4 FCOMB_MMPP_{name}_HEAD{j} = vec4({', '.join(literal(v) for v in head[:, j])});")
        for j in range(3):
            out.append(f"const vec4 FCOMB_MMPP_{name}_TAIL{j} = vec4({', '.join(literal(v) for v in tail[:, j])});")
    return "\n".join(out)


def cpp_block(seg):
    out = []
    for name, (head, tail) in zip(("kLow", "kHigh"), seg):
        out.append(f"inline constexpr MinimaxPpSegment {name}{{")
        out.append("    {{" + "}, {".join(", ".join(literal(v) + "f" for v in head[:, j]) for j in range(3)) + "}},")
        out.append("    {{" + "}, {".join(", ".join(literal(v) + "f" for v in tail[:, j]) for j in range(3)) + "}}};")
    return "\n".join(out)


def replace_block(path, text):
    try:
        replace_source_block(path, text + "\n", "fit_minimax_pp.py")
    except BadInput as e:
        sys.exit(str(e))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fcomb", default=str(ROOT / "build" / "fcomb"))
    ap.add_argument("--write", action="store_true")
    a = ap.parse_args()

    d = direct_fits(a.fcomb, np.minimum(np.exp(np.linspace(np.log(3.1), np.log(10000.0), 64)), 10000.0))
    x = 1.0 / d[:, 0]
    uj_h = np.polynomial.polynomial.polyfit(x, d[:, 1], DEG)
    ut_h = np.polynomial.polynomial.polyfit(x, d[:, 2], 3)
    high = fit_segment(SPLIT, 10000.0, uj_h, lambda n: min(np.polyval(ut_h[::-1], 1.0 / n), n))
    best = None
    for r in np.arange(0.35, 0.56, 0.01):
        nl = np.linspace(1.0, SPLIT, 20)
        uj_l = np.polynomial.polynomial.polyfit(1.0 / nl, r * nl, DEG)
        low = fit_segment(1.0, SPLIT, uj_l, lambda n: n, count=60)
        e = max(max_error(n, (low, high)) for n in np.exp(np.linspace(0.0, np.log(SPLIT), 200)))
        if best is None or e < best[0]:
            best = (e, r, low)
    print(f"segment L: junction {best[1]:.2f} n, max error {best[0]:.6f}")
    seg = (best[2], high)
    ns = np.exp(np.linspace(0.0, np.log(10000.0), 2000))
    errs = np.array([max_error(n, seg) for n in ns])
    for lo, hi in [(1, 3), (3, 5), (5, 20), (20, 200), (200, 10001)]:
        m = (ns >= lo) & (ns < hi)
        print(f"n in [{lo}, {hi}): max |F - c^n| = {errs[m].max():.6f}")
    print(f"overall: {errs.max():.6f} at n = {ns[errs.argmax()]:.4g}")
    print(glsl_block(seg))
    if a.write:
        replace_block(ROOT / "shaders/include/fcomb/f_comb_minimax_pp.glsl", glsl_block(seg))
        replace_block(ROOT / "host/models/f_comb_minimax_pp_constants.hpp", cpp_block(seg))


if __name__ == "__main__":
    main()
