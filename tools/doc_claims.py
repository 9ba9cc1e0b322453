#!/usr/bin/env python3
"""Checks the numbers and "in every run" statements typed in the docs' prose against the committed data.

The README's tables are generated (tools/readme_tables.py); sentences are not, so each sentence that states a
measured number or a fact about the committed runs is listed here with the computation that makes it true. A
check recomputes the facts from report/data/ and looks for the sentence, built from those facts, in its file
(whitespace and line breaks do not matter). When the data move (a new run, a rerun committed), the check fails
until the sentence is rewritten to what the data say.

Usage:
    doc_claims.py check [--root .]     exit 1 if a sentence is missing or a fact it states no longer holds
    doc_claims.py show  [--root .]     print every sentence as the data make it

Exit codes: 0 ok, 1 a check failed, 2 bad usage or bad input (one line on stderr). Only the standard library.
"""
import os
import re
import sys

from fcomb_tools import BadInput, load_json, sci


def load(root, rel):
    return load_json(os.path.join(root, rel))


def teapot_net(bench):
    """The Teapot's lobe cost net of its no-specular floor, median per model, from one `fcomb bench` file."""
    return {f["name"]: f["net_ratio_to_pow"]["median"] for f in bench.get("fragment", [])
            if f.get("scene") == "teapot" and "net_ratio_to_pow" in f and f["name"] != "no_specular"}


# --- the claims ----------------------------------------------------------------------------------------------------
# Each returns a list of (file, sentence) and a list of failed facts (strings); a sentence is built from the data.


def fragment_net_runs(root):
    """docs/lavapipe-costs.md Finding 5: which lobes cost more or less than pow's lobe net of the Teapot's floor."""
    readme_runs = [teapot_net(load(root, p)) for p in
                   ("report/data/bench.json", "report/data/reruns/bench_1.json", "report/data/reruns/bench_2.json")]
    breakdown = teapot_net(load(root, "report/data/bench_fragment.json"))
    every = readme_runs + [breakdown]
    failed = []

    def above_in_all(name):
        return all(r[name] > 1.0 for r in every)

    def below_in_readme_runs(name):
        return sum(r[name] < 1.0 for r in readme_runs)

    for name in ("f_kub2", "f_comb", "f_comb_minimax"):
        if not above_in_all(name):
            failed.append(f"{name}'s net ratio is not above 1 in every run")
    kub_above = sum(r["f_kub"] > 1.0 for r in every)
    if not kub_above * 2 > len(every) or kub_above == len(every):
        failed.append(f"F_KUB's net ratio is above 1 in {kub_above} of {len(every)} runs, not 'most'")
    for name in ("schlick", "f_kv", "spherical_gaussian"):
        if below_in_readme_runs(name) != len(readme_runs):
            failed.append(f"{name}'s net ratio is not below 1 in all {len(readme_runs)} README runs")
    fast = [r["fast_pow"] for r in readme_runs]
    fast_below = [v for v in fast if v < 1.0]
    fast_above = [v for v in fast if v >= 1.0]
    below_breakdown = sorted(n for n in ("schlick", "f_kv", "spherical_gaussian", "fast_pow") if breakdown[n] < 1.0)
    if below_breakdown != ["spherical_gaussian"]:
        failed.append(f"in bench_fragment.json the net ratios below 1 are {below_breakdown}, not the spherical "
                      "Gaussian's only")
    counts = {0: "none", 1: "one", 2: "two", 3: "all three"}
    sentence = ("Schlick's, F_KV's and the spherical Gaussian's net ratios fall below 1 in the README's three runs, "
                f"the fast pow's in {counts[len(fast_below)]} of them "
                f"({', '.join(f'{v:.2f}' for v in fast_below) or '-'}; "
                f"{' and '.join(f'{v:.2f}' for v in fast_above) or '-'} in the others), and in "
                "`bench_fragment.json`'s only the spherical Gaussian's does")
    # The same facts, in the sentences that state them without numbers (the facts above are what make them true).
    return [("docs/lavapipe-costs.md", sentence),
            ("docs/lavapipe-costs.md", "F_KUB2, F_COMB and the minimax are the ones that cost more than pow's lobe in "
                                       "the Teapot's net columns in every run (the README's three and "
                                       "`report/data/bench_fragment.json`'s), F_KUB in most"),
            ("README.md", "net of it Schlick, F_KV and the spherical Gaussian cost less than pow's lobe, fast pow about "
                          "as much, and F_KUB2, F_COMB and the minimax F_COMB more, in the medians of each of the three "
                          "runs")], failed


def per_pixel_op_counts(root):
    """docs/engine-integration.md: the per-pixel minimax's SPIR-V instruction counts, both spellings."""
    ops = load(root, "report/data/bench_per_pixel.json")["op_counts"]
    one, both = ops["f_comb_minimax_pp"]["total"], ops["f_comb_minimax_pp_both"]["total"]
    return [("docs/engine-integration.md", f"| {one} (both-segments spelling: {both}) |")], []


# The lobes whose tolerance is the float32 rounding of a polynomial (or a fit's arithmetic), not a builtin's bound.
BUILTIN_BOUND = {"blinn_phong", "phong", "schlick", "spherical_gaussian"}


def conformance_tolerance_use(root):
    """docs/conformance.md: how much of their tolerance the models use on the committed run."""
    conform = load(root, "report/data/conform.json")
    by = {v["name"]: v["max_tolerance_ratio"] for v in conform["variants"]}
    poly = [v["max_tolerance_ratio"] for v in conform["variants"]
            if v["name"] not in BUILTIN_BOUND and v.get("block") != "brdf"]
    lo, hi = min(poly), max(poly)
    return [("docs/conformance.md", f"lavapipe sits at {by['blinn_phong']:.3f} and {by['spherical_gaussian']:.3f} "
                                    "of it"),
            ("docs/conformance.md", f"The other models (the polynomials, the fitted pow and the per-pixel fits, "
                                    f"float32 and float16) use {lo:.2g} to {hi:.2g} of their tolerance on "
                                    "lavapipe")], []


def budget_gpu_errors(root):
    """README "Error budgets": pow's measured GPU error in the top band and the polynomials' largest departure from
    their formulas, the two figures the error-budget selector charges (host/analysis/error_budget.cpp)."""
    conform = load(root, "report/data/conform.json")
    by = {v["name"]: v for v in conform["variants"]}
    top = next(b["max_abs"] for b in by["blinn_phong"]["approximation_error"] if b["band"] == "[1000, 10000]")
    poly = max(by[m]["max_abs_vs_reference"] for m in ("f_kv", "f_kub", "f_kub2", "f_comb", "f_comb_minimax", "fast_pow"))
    failed = [] if poly <= 4.1e-7 else [f"the polynomials depart from their formulas by {poly:.3g}, above 4.1e-7"]
    return [("README.md", f"exp2/log2 put pow {sci(top)} from cⁿ for n ∈ [1000, 10000]"),
            ("README.md", "(≤ 4.1·10⁻⁷ for the polynomial budget models)")], failed


CLAIMS = [fragment_net_runs, per_pixel_op_counts, conformance_tolerance_use, budget_gpu_errors]


def flat(text):
    return re.sub(r"\s+", " ", text)


def run(root, show):
    failures = []
    for claim in CLAIMS:
        sentences, failed = claim(root)
        failures += [f"{claim.__name__}: {f}" for f in failed]
        for path, sentence in sentences:
            if show:
                print(f"{path}: {sentence}")
                continue
            try:
                with open(os.path.join(root, path), encoding="utf-8") as f:
                    text = flat(f.read())
            except OSError as e:
                raise BadInput(f"{path}: {e.strerror}")
            if flat(sentence) not in text:
                failures.append(f"{claim.__name__}: {path} does not say what the data say: \"{sentence}\"")
    for f in failures:
        print(f"doc_claims: {f}", file=sys.stderr)
    if not show and not failures:
        print(f"doc_claims: {len(CLAIMS)} claims hold")
    return 1 if failures else 0


def main(argv):
    if len(argv) < 2 or argv[1] not in ("check", "show") or len(argv) not in (2, 4) or \
            (len(argv) == 4 and argv[2] != "--root"):
        print("usage: doc_claims.py check|show [--root DIR]", file=sys.stderr)
        return 2
    root = argv[3] if len(argv) == 4 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    try:
        return run(root, argv[1] == "show")
    except (BadInput, KeyError) as e:
        print(f"doc_claims: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
