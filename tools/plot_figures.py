#!/usr/bin/env python3
"""Plot the paper's Figs. 1-7 (plus two extra figures) from `fcomb analyze` output.

Usage:
    plot_figures.py ANALYZE_DIR [--out DIR]

ANALYZE_DIR must contain curves.csv, metrics.csv, connect.csv and near_connect.csv as written by
`fcomb analyze`. PNGs go to DIR (default ANALYZE_DIR/figures); each is written to a temporary file in
DIR and renamed into place. One line per written file is printed to stdout.

Exit status: 0 success, 1 failure writing output, 2 bad usage or bad input.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fcomb_tools import atomic_path  # noqa: E402

PROG = "plot_figures"
DPI = 150
FIGSIZE = (7.0, 4.5)

# One colour (and display label) per model, shared by every figure. Keys are the metrics.csv model
# names; CURVE_MODEL maps curves.csv / near_connect.csv column names onto them.
MODEL_STYLE = {
    "blinn_phong": {"color": "black", "label": r"$F_B$ (Blinn-Phong)"},
    "phong": {"color": "tab:gray", "label": "Phong"},
    "schlick": {"color": "tab:brown", "label": "Schlick"},
    "spherical_gaussian": {"color": "tab:pink", "label": "spherical Gaussian"},
    "f_kv": {"color": "tab:blue", "label": r"$F_{KV}$"},
    "f_kub": {"color": "tab:orange", "label": r"$F_{KUB}$"},
    "f_kub2": {"color": "tab:green", "label": r"$F_{KUB2}$"},
    "f_comb": {"color": "tab:red", "label": r"$F_{COMB}$"},
}
CURVE_MODEL = {
    "F_B": "blinn_phong",
    "F_KV": "f_kv",
    "F_KUB": "f_kub",
    "F_KUB2": "f_kub2",
    "F_COMB": "f_comb",
    "schlick": "schlick",
    "spherical_gaussian": "spherical_gaussian",
}
# connect.csv sources.
CONNECT_STYLE = {
    "connect_exact_rad": {"color": "black", "label": "exact root", "ls": "-"},
    "connect_paper_precise_rad": {"color": "tab:purple", "label": "paper, precise formula", "ls": "--"},
    "connect_paper_simplified_rad": {"color": "tab:olive", "label": "paper, simplified (powers of 2)", "ls": "-."},
}
# Colours for the per-n lines of Fig. 3.
NEAR_CONNECT_COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]

PAPER_N_RANGE = (5, 256)
FULL_N_RANGE = (1, 1000)
PAPER_KV_SHARE_PCT = 40.2
PAPER_REL_EPICENTER_PCT = 3.04
PAPER_MAX_ABS = {"f_comb": 0.06, "f_kub": 0.1, "f_kv": 0.28}
FB_CUTOFF = 1e-3  # curve figures extend to where F_B drops below this
LOG_Y_RATIO = 20.0  # Fig. 7 switches to log y when the data exceed the paper lines this much
LOG_Y_DECADES = 6  # ... and show at most this many decades

# Columns each input must have (the ones this script reads; extra columns are ignored).
REQUIRED = {
    "curves.csv": ["n", "gamma_rad", "F_B", "F_KV", "F_KUB", "F_KUB2", "F_COMB"],
    "metrics.csv": ["model", "source", "n", "max_abs", "max_rel_epicenter",
                    "kv_share_angle", "kv_share_arc"],
    "connect.csv": ["n", "connect_exact_rad", "connect_paper_precise_rad",
                    "connect_paper_simplified_rad"],
    "near_connect.csv": ["n", "gamma_rad", "F_KV", "F_KUB2"],
}
STRING_COLUMNS = {"model", "source"}


UMASK = os.umask(0)
os.umask(UMASK)


class InputError(Exception):
    """Bad input: reported as a one-line error with exit status 2."""


# ---------------------------------------------------------------------------------------------------
# Input


def load_csv(path: str, required: list[str]) -> dict[str, np.ndarray]:
    """Read a header-row CSV into column arrays; numeric columns become float (empty field -> NaN)."""
    name = os.path.basename(path)
    if not os.path.isfile(path):
        raise InputError(f"missing input file {path}")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise InputError(f"{name}: file is empty")
            header = [h.strip() for h in header]
            missing = [c for c in required if c not in header]
            if missing:
                raise InputError(f"{name}: missing column(s) {', '.join(missing)}")
            idx = {c: header.index(c) for c in required}
            raw: dict[str, list] = {c: [] for c in required}
            for lineno, row in enumerate(reader, start=2):
                if not row or all(not cell.strip() for cell in row):
                    continue
                if len(row) < len(header):
                    raise InputError(f"{name}:{lineno}: expected {len(header)} fields, got {len(row)}")
                for c, i in idx.items():
                    cell = row[i].strip()
                    if c in STRING_COLUMNS:
                        raw[c].append(cell)
                    elif cell == "":
                        raw[c].append(math.nan)
                    else:
                        try:
                            raw[c].append(float(cell))
                        except ValueError:
                            raise InputError(f"{name}:{lineno}: column {c}: not a number: {cell!r}") from None
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{name}: cannot read: {e}") from None
    if not raw[required[0]]:
        raise InputError(f"{name}: no data rows")
    return {c: np.array(v, dtype=object if c in STRING_COLUMNS else float) for c, v in raw.items()}


def select(table: dict[str, np.ndarray], mask: np.ndarray) -> dict[str, np.ndarray]:
    return {c: v[mask] for c, v in table.items()}


def rows_for_n(table: dict[str, np.ndarray], n: float, what: str) -> dict[str, np.ndarray]:
    sub = select(table, np.isclose(table["n"], n))
    if sub["n"].size == 0:
        raise InputError(f"{what}: no rows for n = {n:g}")
    order = np.argsort(sub["gamma_rad"], kind="stable")
    return {c: v[order] for c, v in sub.items()}


def metric_series(metrics, model, source, n_range, column):
    """(n, values) for one model/source over n_range, sorted by n."""
    lo, hi = n_range
    mask = (metrics["model"] == model) & (metrics["source"] == source) \
        & (metrics["n"] >= lo) & (metrics["n"] <= hi)
    n = metrics["n"][mask]
    y = metrics[column][mask]
    if n.size == 0:
        raise InputError(f"metrics.csv: no rows for model={model} source={source} n in [{lo}, {hi}]")
    if not np.any(np.isfinite(y)):
        raise InputError(f"metrics.csv: {column} is empty for model={model} source={source} n in [{lo}, {hi}]")
    order = np.argsort(n, kind="stable")
    return n[order], y[order]


def connect_at(connect, n: float) -> float:
    mask = np.isclose(connect["n"], n)
    vals = connect["connect_exact_rad"][mask]
    if vals.size == 0 or not np.isfinite(vals[0]):
        raise InputError(f"connect.csv: no exact connect angle for n = {n:g}")
    return float(vals[0])


# ---------------------------------------------------------------------------------------------------
# Helpers


def new_axes(title: str, xlabel: str, ylabel: str):
    fig, ax = plt.subplots(figsize=FIGSIZE)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.35)
    return fig, ax


def fb_cutoff_deg(gamma_rad: np.ndarray, fb: np.ndarray) -> float:
    """First angle (degrees) where F_B < FB_CUTOFF, or the last sampled angle."""
    below = np.nonzero(fb < FB_CUTOFF)[0]
    g = gamma_rad[below[0]] if below.size else gamma_rad[-1]
    return float(np.degrees(g))


def plot_curves(title: str, data, columns: list[str]):
    """Curve figure (Figs. 1, 2, 4): columns of curves.csv vs gamma in degrees."""
    x = np.degrees(data["gamma_rad"])
    fig, ax = new_axes(title, r"$\gamma$ (degrees)", r"reflectance (dimensionless, $F_B = \cos^n\gamma$)")
    for col in columns:
        style = MODEL_STYLE[CURVE_MODEL[col]]
        lw = 2.4 if col == "F_B" else 1.6
        ls = ":" if col == "F_B" else "-"
        ax.plot(x, data[col], color=style["color"], lw=lw, ls=ls, label=style["label"], zorder=3 if col != "F_B" else 2)
    ax.set_xlim(0.0, fb_cutoff_deg(data["gamma_rad"], data["F_B"]))
    # F_KV may be unclipped (it goes strongly negative past its root); keep the view on [0, 1].
    ax.set_ylim(-0.05, 1.05)
    return fig, ax


def set_error_y_scale(ax, series: list[np.ndarray], small_level: float | None = None) -> None:
    """Linear y from 0 unless the data reach more than LOG_Y_RATIO times small_level (a level that
    must stay readable, e.g. the smallest paper line); with small_level None always use log y.
    A log axis shows at most LOG_Y_DECADES decades below the maximum."""
    pos = np.concatenate([y[np.isfinite(y) & (y > 0)] for y in series] or [np.empty(0)])
    if pos.size == 0:
        ax.set_ylim(bottom=0.0)
        return
    hi, lo = float(pos.max()), float(pos.min())
    if small_level is not None and hi <= LOG_Y_RATIO * small_level:
        ax.set_ylim(bottom=0.0)
        return
    if small_level is not None:
        lo = min(lo, small_level)
    ax.set_yscale("log")
    ax.set_ylim(max(lo, hi * 10.0 ** -LOG_Y_DECADES) / 1.5, hi * 1.5)
    ax.set_ylabel(ax.get_ylabel() + ", log scale")


def nanmean_or_nan(y: np.ndarray) -> float:
    y = y[np.isfinite(y)]
    return float(y.mean()) if y.size else math.nan


# ---------------------------------------------------------------------------------------------------
# Figures (each returns a matplotlib Figure; InputError if the data it needs is absent)


def fig1_n80(d):
    data = rows_for_n(d["curves"], 80, "curves.csv")
    fig, ax = plot_curves(r"Fig. 1: $F_B$, $F_{KV}$, $F_{KUB}$ at $n = 80$", data, ["F_B", "F_KV", "F_KUB"])
    ax.legend(loc="best")
    return fig


def fig2_n70(d):
    data = rows_for_n(d["curves"], 70, "curves.csv")
    fig, ax = plot_curves(r"Fig. 2: $F_B$, $F_{KV}$, $F_{KUB2}$ at $n = 70$", data, ["F_B", "F_KV", "F_KUB2"])
    ax.legend(loc="best")
    return fig


def fig3_near_connect(d):
    near = d["near_connect"]
    ns = [n for n in np.unique(near["n"]) if np.isfinite(n)]
    if not ns:
        raise InputError("near_connect.csv: no finite n values")
    fig, ax = new_axes(r"Fig. 3: deviation $F_{KV} - F_{KUB2}$ near connect($n$)",
                       r"$\gamma$ − connect($n$) (degrees)", r"$F_{KV} - F_{KUB2}$ (dimensionless)")
    for i, n in enumerate(ns):
        data = rows_for_n(near, n, "near_connect.csv")
        try:
            c0 = connect_at(d["connect"], n)
        except InputError:
            # The window is centred on the exact connect angle by construction.
            g = data["gamma_rad"]
            c0 = 0.5 * (np.nanmin(g) + np.nanmax(g))
        ax.plot(np.degrees(data["gamma_rad"] - c0), data["F_KV"] - data["F_KUB2"],
                color=NEAR_CONNECT_COLORS[i % len(NEAR_CONNECT_COLORS)], lw=1.6,
                label=rf"$n = {n:g}$ (connect = {np.degrees(c0):.2f}°)")
    ax.axvline(0.0, color="black", ls="--", lw=1.0, label=r"$\gamma$ = connect($n$)")
    ax.axhline(0.0, color="black", lw=0.8)
    ax.legend(loc="best", fontsize="small")
    return fig


def fig4_n36(d):
    data = rows_for_n(d["curves"], 36, "curves.csv")
    c0 = connect_at(d["connect"], 36)
    fig, ax = plot_curves(r"Fig. 4: $F_{COMB}$, $F_{KUB}$, $F_{KV}$, $F_B$ at $n = 36$", data,
                          ["F_B", "F_KV", "F_KUB", "F_COMB"])
    ax.axvline(np.degrees(c0), color="dimgray", ls="--", lw=1.2,
               label=f"connect(36) = {np.degrees(c0):.2f}° (exact)")
    ax.legend(loc="best")
    return fig


def fig5_kv_share(d):
    m = d["metrics"]
    fig, ax = new_axes(r"Fig. 5: share of $F_{COMB}$ computed as $F_{KV}$ (exact coefficients)",
                       r"shininess $n$", r"share computed as $F_{KV}$ (%)")
    styles = {"kv_share_angle": ("by angle", "-"), "kv_share_arc": ("by arc length", "-")}
    colors = {"kv_share_angle": "tab:red", "kv_share_arc": "tab:blue"}
    for col, (what, ls) in styles.items():
        n, y = metric_series(m, "f_comb", "exact", PAPER_N_RANGE, col)
        y = 100.0 * y
        mean = nanmean_or_nan(y)
        ax.plot(n, y, color=colors[col], ls=ls, lw=1.6,
                label=f"measured {what} (mean {mean:.1f} %)")
    ax.axhline(PAPER_KV_SHARE_PCT, color="black", ls="--", lw=1.2,
               label=f"paper: {PAPER_KV_SHARE_PCT:.1f} % (mean)")
    ax.set_xlim(*PAPER_N_RANGE)
    ax.legend(loc="best")
    return fig


def fig6_rel_epicenter(d):
    m = d["metrics"]
    fig, ax = new_axes("Fig. 6: max relative error in the epicenter zone vs $F_B$ (exact coefficients)",
                       r"shininess $n$", r"max relative error $\delta$ (%)")
    for model in ["f_comb", "f_kub", "f_kv"]:
        n, y = metric_series(m, model, "exact", PAPER_N_RANGE, "max_rel_epicenter")
        style = MODEL_STYLE[model]
        # The curves coincide over much of the range; draw F_COMB wider underneath so it stays visible.
        lw = 3.6 if model == "f_comb" else 1.6
        ax.plot(n, 100.0 * y, color=style["color"], lw=lw, label=style["label"])
    ax.axhline(PAPER_REL_EPICENTER_PCT, color="black", ls="--", lw=1.2,
               label=f"paper: {PAPER_REL_EPICENTER_PCT:.2f} %")
    ax.set_xlim(*PAPER_N_RANGE)
    ax.legend(loc="best")
    return fig


def fig7_max_abs(d):
    m = d["metrics"]
    fig, ax = new_axes(r"Fig. 7: max absolute error vs $F_B$ (exact coefficients)",
                       r"shininess $n$", r"max absolute error $\Delta$ (dimensionless)")
    ys = []
    for model in ["f_comb", "f_kub", "f_kv"]:
        n, y = metric_series(m, model, "exact", PAPER_N_RANGE, "max_abs")
        ys.append(y)
        style = MODEL_STYLE[model]
        ax.plot(n, y, color=style["color"], lw=1.6, label=f"{style['label']} (max {np.nanmax(y):.3g})")
        ax.axhline(PAPER_MAX_ABS[model], color=style["color"], ls="--", lw=1.1,
                   label=f"paper max {style['label']} = {PAPER_MAX_ABS[model]:g}")
    ax.set_xlim(*PAPER_N_RANGE)
    set_error_y_scale(ax, ys, small_level=min(PAPER_MAX_ABS.values()))
    ax.legend(loc="best", fontsize="small", ncol=2)
    return fig


def fig7b_max_abs_all_models(d):
    m = d["metrics"]
    fig, ax = new_axes("Max absolute error vs $F_B$, all models (exact coefficients)",
                       r"shininess $n$ (log scale)", r"max absolute error $\Delta$ (dimensionless)")
    ys = []
    for model, style in MODEL_STYLE.items():
        n, y = metric_series(m, model, "exact", FULL_N_RANGE, "max_abs")
        ys.append(y)
        label = style["label"]
        if np.all(y[np.isfinite(y)] == 0):
            label += " (≡ 0)"  # e.g. the reference itself; invisible on a log axis
        ax.plot(n, y, color=style["color"], lw=1.4, label=label)
    ax.set_xscale("log")
    ax.set_xlim(*FULL_N_RANGE)
    set_error_y_scale(ax, ys)  # errors span decades across models and n
    ax.grid(True, which="minor", alpha=0.15)
    ax.legend(loc="best", fontsize="small", ncol=2)
    return fig


def fig_connect_sources(d):
    con = d["connect"]
    order = np.argsort(con["n"], kind="stable")
    n = con["n"][order]
    exact = np.degrees(con["connect_exact_rad"][order])
    if not np.any(np.isfinite(exact)):
        raise InputError("connect.csv: connect_exact_rad has no values")
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(FIGSIZE[0], FIGSIZE[1] * 1.35), sharex=True,
                                   gridspec_kw={"height_ratios": [3, 2]})
    ax1.set_title(r"Connect angle between $F_{KV}$ and $F_{KUB2}$: exact root vs paper's formulas")
    ax1.set_ylabel("connect($n$) (degrees)")
    ax2.set_ylabel("difference from exact\n(degrees)")
    ax2.set_xlabel(r"shininess $n$")
    for col, style in CONNECT_STYLE.items():
        y = np.degrees(con[col][order])
        if not np.any(np.isfinite(y)):
            continue  # e.g. a source that is not applicable anywhere
        kw = {"color": style["color"], "ls": style["ls"], "lw": 1.6}
        ax1.plot(n, y, label=style["label"], **kw)
        if col != "connect_exact_rad":
            diff = y - exact
            ax2.plot(n, diff, label=f"{style['label']} (max |diff| {np.nanmax(np.abs(diff)):.2f}°)", **kw)
    ax2.axhline(0.0, color="black", lw=0.8)
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.35)
        ax.axvline(32, color="gray", ls=":", lw=1.0)
    ax1.axvline(100, color="gray", ls=":", lw=1.0)
    ax1.legend(loc="upper right", title="dotted: formula branches at n = 32, 100", title_fontsize="small")
    if ax2.get_legend_handles_labels()[0]:
        ax2.legend(loc="best", fontsize="small")
    fig.tight_layout()
    return fig


FIGURES = [
    ("fig1_n80.png", fig1_n80),
    ("fig2_n70.png", fig2_n70),
    ("fig3_near_connect.png", fig3_near_connect),
    ("fig4_n36.png", fig4_n36),
    ("fig5_kv_share.png", fig5_kv_share),
    ("fig6_rel_epicenter.png", fig6_rel_epicenter),
    ("fig7_max_abs.png", fig7_max_abs),
    ("fig7b_max_abs_all_models.png", fig7b_max_abs_all_models),
    ("fig_connect_sources.png", fig_connect_sources),
]


# ---------------------------------------------------------------------------------------------------
# Output


def save_atomic(fig, path: str) -> None:
    """Write a PNG to a temp file in the target directory, then rename it into place."""
    with atomic_path(path, 0o666 & ~UMASK) as tmp:
        fig.savefig(tmp, format="png", dpi=DPI)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog=PROG, description="Plot the paper's figures from `fcomb analyze` output.")
    parser.add_argument("analyze_dir", metavar="ANALYZE_DIR", help="directory written by `fcomb analyze`")
    parser.add_argument("--out", metavar="DIR", help="output directory (default: ANALYZE_DIR/figures)")
    args = parser.parse_args(argv)  # bad usage: argparse prints usage and exits 2

    out_dir = args.out if args.out is not None else os.path.join(args.analyze_dir, "figures")
    try:
        if not os.path.isdir(args.analyze_dir):
            raise InputError(f"not a directory: {args.analyze_dir}")
        if os.path.exists(out_dir) and not os.path.isdir(out_dir):
            raise InputError(f"--out exists and is not a directory: {out_dir}")
        d = {os.path.splitext(name)[0]: load_csv(os.path.join(args.analyze_dir, name), cols)
             for name, cols in REQUIRED.items()}
        # Build every figure before writing any, so bad input leaves no partial set behind.
        built = []
        for name, fn in FIGURES:
            built.append((name, fn(d)))
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2

    try:
        os.makedirs(out_dir, exist_ok=True)
        for name, fig in built:
            path = os.path.join(out_dir, name)
            save_atomic(fig, path)
            plt.close(fig)
            print(path)
    except OSError as e:
        print(f"{PROG}: error: cannot write output: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
