#!/usr/bin/env python3
"""Generates the fast pow's constants (fcomb_fast_pow, issue 14 item 5): two cubics, one for log2 and one for exp2,
each a minimax fit of relative error with its ends pinned.

  tools/fit_fast_pow.py [--write]

  log2 m = x p(x), x = m - 1, m in [sqrt(1/2), sqrt 2): p is a cubic interpolating log2(1 + x) / x at both ends
      (so log2 is exact at m = sqrt(1/2) and sqrt 2, and continuous where the exponent steps), its one free
      direction left to minimise max |x p(x) / log2(1 + x) - 1|.
  2^f = q(f), f in [0, 1): q(f) = 1 + f + f (f - 1) (b0 + b1 f), so q(0) = 1 and q(1) = 2 (continuous where
      floor(y) steps), (b0, b1) minimising max |q(f) / 2^f - 1|.
Method: Lawson's iteratively reweighted least squares on 4000 Chebyshev points (numpy only). The fits' relative
errors, then the whole function's max |fast_pow(c, n) - c^n| over n log-spaced in [1, 10000] and a dense c grid
(in double, with the coefficients rounded to float32 as the shader has them), are printed.
With --write the float32 constants replace the GENERATED blocks of shaders/include/fcomb/fast_pow.glsl and
host/models/fast_pow_constants.hpp. tests/fast_pow_test.cpp pins the bound the committed constants meet.
Exit codes: 0 success, 2 bad usage or a file without its GENERATED block.
"""
import argparse
import pathlib
import sys

import numpy as np

from fcomb_tools import BadInput, replace_source_block

ROOT = pathlib.Path(__file__).resolve().parent.parent
GLSL = ROOT / "shaders/include/fcomb/fast_pow.glsl"
CPP = ROOT / "host/models/fast_pow_constants.hpp"


def lawson(V, y, w, iters=400):
    """min over a of max |(V a - y) w|, by reweighted least squares; returns (a, max error)."""
    ww = np.full(len(y), 1.0 / len(y))
    best = None
    for _ in range(iters):
        s = np.sqrt(ww) * w
        a, *_ = np.linalg.lstsq(V * s[:, None], y * s, rcond=None)
        e = np.abs((V @ a - y) * w)
        if best is None or e.max() < best[1]:
            best = (a, e.max())
        ww = ww * (e + 1e-300)
        ww /= ww.sum()
    return best


def chebyshev(a, b, n=4000):
    return np.cos(np.linspace(0.0, np.pi, n)) * (b - a) / 2 + (b + a) / 2


def fit_log2():
    lo, hi = np.sqrt(0.5) - 1.0, np.sqrt(2.0) - 1.0
    x = chebyshev(lo, hi)
    g = np.log1p(x) / np.log(2.0) / x
    g_lo, g_hi = -0.5 / lo, 0.5 / hi  # log2(1 + x) / x at the ends, exactly
    slope = (g_hi - g_lo) / (hi - lo)
    line = g_lo + (x - lo) * slope
    w = (x - lo) * (x - hi)
    a, err = lawson(np.stack([w, w * x], axis=1), g - line, 1.0 / g)
    P = np.polynomial.polynomial
    p = P.polyadd([g_lo - lo * slope, slope], P.polymul([lo * hi, -(lo + hi), 1.0], a))
    return p, err


def fit_exp2():
    f = chebyshev(0.0, 1.0)
    f = f[(f > 1e-9) & (f < 1.0 - 1e-9)]
    w = f * (f - 1.0)
    (b0, b1), err = lawson(np.stack([w, w * f], axis=1), 2.0**f - 1.0 - f, 1.0 / 2.0**f)
    return np.array([1.0 - b0, b0 - b1, b1]), err  # q = 1 + f (k1 + f (k2 + f k3))


def fast_pow(c, n, p, k):
    """The shader's arithmetic in double (coefficients as given), c a float32 array in [0, 1]."""
    bits = c.astype(np.float32).view(np.int32).astype(np.int64)
    e = (bits - 0x3F3504F3) >> 23
    x = (bits - (e << 23)).astype(np.int32).view(np.float32).astype(np.float64) - 1.0
    log2c = e + x * (p[0] + x * (p[1] + x * (p[2] + x * p[3])))
    y = np.maximum(n * log2c, -127.0)
    i = np.floor(y)
    f = y - i
    return (1.0 + f * (k[0] + f * (k[1] + f * k[2]))) * np.exp2(i)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--write", action="store_true", help="replace the GENERATED blocks")
    args = ap.parse_args()
    p, e_log = fit_log2()
    k, e_exp = fit_exp2()
    p32 = [float(np.float32(v)) for v in p]
    k32 = [float(np.float32(v)) for v in k]
    print(f"log2: p = {p32}, max relative error {e_log:.3e}")
    print(f"exp2: q = 1 + f ({k32[0]!r} + f ({k32[1]!r} + f {k32[2]!r})), max relative error {e_exp:.3e}")
    c = np.concatenate([np.linspace(0.0, 1.0, 100001), 1.0 - np.logspace(-7.5, -1, 4000)]).astype(np.float32)
    worst, at = 0.0, 0.0
    for n in np.logspace(0.0, 4.0, 400):
        err = np.max(np.abs(fast_pow(c, n, p32, k32) - c.astype(np.float64) ** n))
        if err > worst:
            worst, at = err, n
    print(f"max |fast_pow - c^n| over n in [1, 10000]: {worst:.3e} (at n = {at:.4g}); bound e_log / e + e_exp: "
          f"{e_log / np.e + e_exp:.3e}")
    if not args.write:
        return 0
    glsl = "".join(f"const float fcomb_fast_pow_p{j} = {v!r};\n" for j, v in enumerate(p32))
    glsl += "".join(f"const float fcomb_fast_pow_q{j + 1} = {v!r};\n" for j, v in enumerate(k32))
    cpp = "inline constexpr double kLog2P[4] = {" + ", ".join(f"{v!r}" for v in p32) + "};\n"
    cpp += "inline constexpr double kExp2Q[3] = {" + ", ".join(f"{v!r}" for v in k32) + "};\n"
    for path, text in ((GLSL, glsl), (CPP, cpp)):
        try:
            replace_source_block(path, text, "fit_fast_pow.py")
        except BadInput as e:
            print(f"fit_fast_pow: {e}", file=sys.stderr)
            return 2
        print(f"wrote {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
