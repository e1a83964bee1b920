#!/usr/bin/env python3
"""Figures and report for `agvroute experiment` (Haba, Ohzeki & Tanaka, Sci. Rep. 2022, Results).

    plot_results.py DIR            figures (DIR/figures/*.png, *.svg) and DIR/report.md
    plot_results.py --report DIR   the same
    plot_results.py --check DIR [REPORT]   exit 1 unless every table in REPORT (default DIR/report.md)
                                           matches the CSVs in DIR (e.g. docs/results docs/results.md)

Reads DIR/{table,tts,residual,calibrate,schedule,freeze_out,initial_states,runs}.csv as written by the
C++ experiments (a missing file gives an empty section).
Every number in the report is computed here from those CSVs; --check renders the tables again
and recomputes Table 1 independently, so a stale or hand-edited report fails.
A file DIR/notes.md, when present, is included verbatim at the end of the discussion.
"""
import csv
import math
import os
import platform
import statistics
import subprocess
import sys
from collections import defaultdict

# What the paper reports (Table 1 and the text of its Results).
PAPER_TABLE = {
    "greedy": ("Greedy", 603.0, None, 98.9, None),
    "greedy-paper": ("Greedy", 603.0, None, 98.9, None),
    "exact": ("Gurobi", 629.0, None, 97.8, None),
    "sqa-forward": ("Forward annealing", 542.1, 2.3, 84.9, 0.2),
    "sqa-reverse": ("Reverse annealing", 627.4, 1.9, 97.8, 0.1),
    "sqa-reverse-greedy-paper": ("Reverse annealing", 627.4, 1.9, 97.8, 0.1),
}
SOLVER_LABEL = {
    "greedy": "greedy",
    "greedy-paper": "greedy (paper's, literal)",
    "exact": "exact (CBC)",
    "sqa-forward": "SQA forward",
    "sqa-reverse": "SQA reverse",
    "sqa-reverse-greedy-paper": "SQA reverse from greedy-paper",
    "sa": "SA",
    "sa-onehot": "SA one-hot",
    "sqa-reverse@forward-best": "SQA reverse from forward SQA's best read",
    "sqa-reverse@mean-field": "SQA reverse from naive mean field",
    "sqa-reverse@tap": "SQA reverse from TAP",
    "sqa-reverse@sa-onehot": "SQA reverse from SA one-hot's best read",
}
# A reverse annealer's own start (table.csv "start"); another start makes its own row, "solver@start".
OWN_START = {"sqa-reverse": "greedy", "sqa-reverse-greedy-paper": "greedy-paper"}
COLORS = {
    "greedy": "#2ca02c",
    "exact": "#ff7f0e",
    "sqa-forward": "#d62728",
    "sqa-reverse": "#9467bd",
    "greedy-paper": "#8c564b",
    "sqa-reverse-greedy-paper": "#e377c2",
    "sa": "#1f77b4",
    "sa-onehot": "#17becf",
    "sqa-reverse@forward-best": "#c5b0d5",
    "sqa-reverse@mean-field": "#aec7e8",
    "sqa-reverse@tap": "#9edae5",
    "sqa-reverse@sa-onehot": "#ffbb78",
}
MARKERS = {"greedy": "o", "exact": "o", "sqa-forward": "x", "sqa-reverse": "^", "sa": "s", "sa-onehot": "D",
           "greedy-paper": "v", "sqa-reverse-greedy-paper": "<"}
# Reverse annealing's initial states (initial_states.csv).
START_LABEL = {
    "greedy": "greedy (ours)", "greedy-paper": "greedy (paper's)", "forward-best": "forward SQA, best read",
    "mean-field": "naive mean field", "tap": "TAP", "sa-onehot": "SA one-hot, best read",
}
START_COLORS = {"greedy": "#2ca02c", "greedy-paper": "#8c564b", "forward-best": "#d62728", "mean-field": "#1f77b4",
                "tap": "#17becf", "sa-onehot": "#ff7f0e"}


def read_csv(directory, name):
    path = os.path.join(directory, name)
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(text):
    return float(text) if text not in ("", None) else None


def mean_sd(values):
    if not values:
        return None, None
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def mean_se(values):
    if not values:
        return None, None
    return statistics.fmean(values), (statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else 0.0)


def fmt_pm(mean, spread, digits=1):
    if mean is None:
        return "—"
    if spread is None:
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {spread:.{digits}f}"


def fmt_g(value):
    if value is None:
        return "—"
    if value == 0:
        return "0"
    if abs(value) >= 1e4 or abs(value) < 1e-2:
        return f"{value:.2e}"
    return f"{value:.3g}"


# ---------------------------------------------------------------- aggregation

def table_summary(rows):
    """solver (or solver@start) -> (runs, tasks mean, tasks sd, rate% mean, rate% sd, reads, fallbacks mean, solve ms)."""
    by = defaultdict(list)
    order = []
    for r in rows:
        start = r.get("start", "")
        key = r["solver"] if start in ("", OWN_START.get(r["solver"], "")) else f"{r['solver']}@{start}"
        if key not in by:
            order.append(key)
        by[key].append(r)
    out = {}
    for s in order:
        rs = by[s]
        tm, tsd = mean_sd([float(r["completed_tasks"]) for r in rs])
        wm, wsd = mean_sd([100 * float(r["working_rate"]) for r in rs])
        out[s] = dict(runs=len(rs), tasks=(tm, tsd), rate=(wm, wsd), reads=rs[0]["reads"],
                      periods=rs[0]["periods"], agvs=rs[0]["agvs"],
                      fallbacks=statistics.fmean(float(r["fallbacks"]) for r in rs),
                      solve_ms=statistics.fmean(float(r["solve_wall_ms_mean"]) for r in rs),
                      size=statistics.fmean(float(r["mean_problem_size"]) for r in rs))
    return out


def problem_groups(rows):
    """(solver, agvs) -> rows; and agvs -> mean problem size."""
    groups = defaultdict(list)
    sizes = defaultdict(dict)
    for r in rows:
        groups[(r["solver"], int(r["agvs"]))].append(r)
        sizes[int(r["agvs"])][r["problem"]] = int(r["num_vars"])
    mean_size = {a: statistics.fmean(v.values()) for a, v in sizes.items()}
    return groups, mean_size


def tts_points(rows, solver, column):
    """agvs -> (mean size, mean, se, finite count, zero-p_s count, total)."""
    groups, mean_size = problem_groups(rows)
    out = {}
    for (s, agvs), rs in groups.items():
        if s != solver:
            continue
        values = [num(r[column]) for r in rs]
        finite = [v for v in values if v is not None and math.isfinite(v)]
        zero = sum(1 for r in rs if r["p_s"] != "" and float(r["p_s"]) == 0)
        m, se = mean_se(finite)
        out[agvs] = (mean_size[agvs], m, se, len(finite), zero, len(rs))
    return dict(sorted(out.items()))


def residual_points(rows, solver):
    groups, mean_size = problem_groups(rows)
    out = {}
    for (s, agvs), rs in groups.items():
        if s != solver:
            continue
        values = [float(r["residual_energy"]) for r in rs if r["residual_energy"] != ""]
        m, se = mean_se(values)
        out[agvs] = (mean_size[agvs], m, se, len(values))
    return dict(sorted(out.items()))


def calibration_curve(rows):
    """r -> (same, ground, other means, problems)."""
    by = defaultdict(list)
    for r in rows:
        by[float(r["r"])].append(r)
    out = {}
    for rv in sorted(by):
        rs = by[rv]
        out[rv] = tuple(statistics.fmean(float(r[k]) for r in rs) for k in ("same", "ground", "other")) + (len(rs),)
    return out


def calibration_peak(curve):
    if not curve:
        return None
    return max(curve, key=lambda rv: (curve[rv][1], -rv))


# ---------------------------------------------------------------- figures

def setup_matplotlib():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({
        "font.family": "serif", "font.size": 9, "axes.labelsize": 9, "axes.titlesize": 9.5,
        "legend.fontsize": 8, "xtick.labelsize": 8, "ytick.labelsize": 8, "axes.grid": True,
        "grid.alpha": 0.3, "grid.linewidth": 0.5, "axes.spines.top": False, "axes.spines.right": False,
        "savefig.bbox": "tight", "savefig.dpi": 200, "svg.fonttype": "none",
    })
    return plt


def save(fig, directory, stem):
    figures = os.path.join(directory, "figures")
    os.makedirs(figures, exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(figures, f"{stem}.{ext}"))


def empty_note(ax, text="no rows yet"):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="gray")


def figure_table(plt, directory, summary):
    # One panel above the other, sharing the solver axis: twelve labels fit under one panel's width.
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 5.2), sharex=True)
    solvers = list(summary)
    x = list(range(len(solvers)))
    width = 0.38
    for ax, key, paper_index, label in ((axes[0], "tasks", 1, "completed tasks"),
                                        (axes[1], "rate", 3, "working rate (%)")):
        ours = [summary[s][key][0] for s in solvers]
        err = [summary[s][key][1] for s in solvers]
        ax.bar([i - width / 2 for i in x], ours, width, yerr=err, capsize=2.5,
               color=[COLORS.get(s, "gray") for s in solvers], label="this reproduction (mean ± sd)")
        paper = [PAPER_TABLE[s][paper_index] if s in PAPER_TABLE else float("nan") for s in solvers]
        paper_err = [(PAPER_TABLE[s][paper_index + 1] or 0) if s in PAPER_TABLE else 0 for s in solvers]
        ax.bar([i + width / 2 for i in x], paper, width, yerr=paper_err, capsize=2.5, color="white",
               edgecolor="black", hatch="///", linewidth=0.6, label="paper (Table 1)")
        ax.set_xticks(x)
        ax.set_xticklabels([SOLVER_LABEL.get(s, s) for s in solvers], rotation=35, ha="right")
        ax.set_ylabel(label)
        ax.grid(axis="x", visible=False)
        if not solvers:
            empty_note(ax)
    if summary:
        s0 = next(iter(summary.values()))
        axes[0].set_title(f"{s0['agvs']} AGVs, {s0['periods']} periods (paper: 20, 500)")
        axes[1].set_title("share of AGV steps spent moving")
        lo = min([v["rate"][0] for v in summary.values()] + [84.9])
        axes[1].set_ylim(max(0, lo - 10), 100)
        tasks = [v["tasks"][0] for v in summary.values()] + [542.1, 629.0]
        axes[0].set_ylim(0.85 * min(tasks), 1.04 * max(tasks))
    handles, labels = axes[0].get_legend_handles_labels()
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.legend(handles, labels, loc="upper center", ncol=2, frameon=False)
    save(fig, directory, "table")
    plt.close(fig)


def plot_series(ax, points, solver, label, linestyle="-"):
    if not points:
        return
    xs = [p[0] for p in points.values() if p[1] is not None]
    ys = [p[1] for p in points.values() if p[1] is not None]
    es = [p[2] for p in points.values() if p[1] is not None]
    ax.errorbar(xs, ys, yerr=es, marker=MARKERS.get(solver, "o"), ms=4, capsize=2.5, lw=1, ls=linestyle,
                color=COLORS.get(solver, "gray"), label=label, mfc="none" if solver == "sqa-reverse" else None)


def mark_zero_ps(ax, points, solver, y_top):
    """Sizes where p_s = 0 for some problems: a downward marker at the top with k/n."""
    for size, m, se, finite, zero, total in points.values():
        if zero:
            ax.plot([size], [y_top], marker="v", color=COLORS.get(solver, "gray"), ms=5, ls="none", clip_on=False)
            ax.annotate(f"{zero}/{total}", (size, y_top), textcoords="offset points", xytext=(0, 5), ha="center",
                        va="bottom", rotation=90, fontsize=6, color=COLORS.get(solver, "gray"))


def figure_tts(plt, directory, rows):
    fig, axes = plt.subplots(1, 2, figsize=(7.2, 3.6), sharey=True)
    exact = tts_points(rows, "exact", "time_to_optimum_wall_us")
    series = {
        "qpu": [("sqa-reverse", "tts99_qpu_us", "SQA reverse, TTS(0.99), QPU-equivalent µs"),
                ("sqa-reverse-greedy-paper", "tts99_qpu_us", "SQA reverse from greedy-paper, QPU-equivalent µs")],
        "wall": [("sqa-reverse", "time_to_optimum_wall_us", "SQA reverse, TTS(0.99)"),
                 ("sa-onehot", "time_to_optimum_wall_us", "SA one-hot, TTS(0.99)"),
                 ("sa", "time_to_optimum_wall_us", "SA, TTS(0.99)")],
    }
    all_values = []
    for ax, key, title in ((axes[0], "qpu", "(a) as in the paper: annealer in QPU time"),
                           (axes[1], "wall", "(b) wall-clock on this machine (1 core)")):
        plot_series(ax, exact, "exact", "exact (CBC), wall-clock to proven optimum")
        all_values += [p[1] for p in exact.values() if p[1]]
        for solver, column, label in series[key]:
            points = tts_points(rows, solver, column)
            plot_series(ax, points, solver, label)
            all_values += [p[1] for p in points.values() if p[1]]
        ax.set_xlabel("problem size (candidate routes = QUBO variables)")
        ax.set_title(title)
        ax.set_yscale("log")
    if all_values:
        top = max(all_values) * 30
        for ax, key in ((axes[0], "qpu"), (axes[1], "wall")):
            for k, (solver, column, _) in enumerate(series[key]):  # one row of markers per solver
                mark_zero_ps(ax, tts_points(rows, solver, column), solver, top / 12 ** k)
            ax.set_ylim(min(all_values) / 3, top * 40)
        seen = {}
        for ax in axes:
            for handle, label in zip(*ax.get_legend_handles_labels()):
                seen.setdefault(label, handle)
        fig.legend(list(seen.values()), list(seen.keys()), loc="lower center", ncol=3, fontsize=7, frameon=False,
                   bbox_to_anchor=(0.5, 0.06))
    else:
        empty_note(axes[0])
    axes[0].set_ylabel("time to solution (µs)")
    fig.text(0.5, 0.0, "▼ k/n: p_s = 0 (no read at the optimum) on k of n problems; those are left out of the mean. "
             "Error bars: standard error.", fontsize=6.5, ha="center")
    fig.tight_layout(rect=(0, 0.17, 1, 1))
    save(fig, directory, "tts")
    plt.close(fig)


def figure_residual(plt, directory, rows):
    fig, ax = plt.subplots(figsize=(4.6, 3.0))
    any_points = False
    for solver, label in (("sqa-reverse", "SQA reverse"), ("sqa-reverse-greedy-paper", "SQA reverse from greedy-paper"),
                          ("sqa-forward", "SQA forward"), ("greedy", "greedy plan"),
                          ("greedy-paper", "greedy-paper plan")):
        points = residual_points(rows, solver)
        if points:
            any_points = True
        plot_series(ax, points, solver, label)
    ax.set_xlabel("problem size (candidate routes = QUBO variables)")
    ax.set_ylabel(r"residual energy $(\langle E\rangle - E_{\min}) / E_{\min}$")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_ylim(bottom=0)
    if any_points:
        ax.legend(framealpha=0.9)
    else:
        empty_note(ax)
    ax.set_title("mean over problems, error bars: standard error", fontsize=8)
    fig.tight_layout()
    save(fig, directory, "residual")
    plt.close(fig)


def figure_calibrate(plt, directory, rows):
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(7.2, 3.0), gridspec_kw={"width_ratios": [1.35, 1]})
    curve = calibration_curve(rows)
    if curve:
        rs = list(curve)
        same = [curve[r][0] for r in rs]
        ground = [curve[r][1] for r in rs]
        other = [curve[r][2] for r in rs]
        ax.stackplot(rs, same, ground, other, colors=["#d62728", "#2ca02c", "#9e9e9e"], alpha=0.85,
                     labels=["same state as the greedy start", "ground state (not the start)", "other state"])
        peak = calibration_peak(curve)
        for a in (ax, zoom):
            a.axvline(peak, color="black", lw=0.8, ls="--", label=f"our ground-state peak, r = {peak:.2f}")
            a.axvline(0.45, color="black", lw=0.8, ls=":", label="paper's peak, r = 0.45")
            a.set_xlim(min(rs), max(rs))
            a.set_xlabel("reversal distance r")
        handles, labels = ax.get_legend_handles_labels()
        fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=7, frameon=False)
        by = defaultdict(list)
        for r in rows:
            by[float(r["r"])].append(float(r["ground"]))
        means = [mean_se(by[r]) for r in rs]
        zoom.errorbar(rs, [m for m, _ in means], yerr=[e for _, e in means], color="#2ca02c", marker="o", ms=3.5,
                      capsize=2.5, lw=1)
        zoom.set_ylim(bottom=0)
        zoom.set_ylabel("ground-state share (mean ± s.e.)")
        zoom.set_title("ground-state share alone", fontsize=8.5)
    else:
        empty_note(ax)
    ax.set_ylim(0, 1)
    ax.set_ylabel("mean share of reads")
    ax.grid(False)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    save(fig, directory, "calibrate")
    plt.close(fig)


def figure_freeze_out(plt, directory, rows):
    fig, ax = plt.subplots(figsize=(5.2, 3.2))
    fit = freeze_out_fit(rows)
    if fit:
        grid, best, _ = fit
        by = defaultdict(lambda: defaultdict(list))
        for r in rows:
            by[(float(r["kappa"]), float(r["sweeps_per_us"]))][float(r["r"])].append(float(r["same"]))
        rs = sorted({float(r["r"]) for r in rows})
        paper = {float(r["r"]): float(r["paper_same"]) for r in rows}
        ax.plot(rs, [paper[r] for r in rs], color="black", lw=2.2, ls="--", label="paper's text (read, not data)")
        per_us = best[1]
        cmap = plt.get_cmap("viridis")
        kappas = sorted(k for k, s in grid if s == per_us)
        for i, k in enumerate(kappas):
            curve = by[(k, per_us)]
            ax.plot(rs, [statistics.fmean(curve[r]) for r in rs], color=cmap(i / max(1, len(kappas) - 1)),
                    lw=2.4 if (k, per_us) == best else 1, marker="o", ms=2.5,
                    label=f"κ = {k:g}" + (" (fit)" if (k, per_us) == best else ""))
        ax.set_title(f"'same' share vs r, {per_us:g} sweeps/µs (the fit's)", fontsize=8.5)
        ax.legend(fontsize=6.5, ncol=2, framealpha=0.9)
    else:
        empty_note(ax)
    ax.set_xlabel("reversal distance r")
    ax.set_ylabel("share of reads that return the start")
    ax.set_ylim(-0.02, 1.02)
    fig.tight_layout()
    save(fig, directory, "freeze_out")
    plt.close(fig)


def figure_initial_states(plt, directory, rows):
    fig, axes = plt.subplots(1, 2, figsize=(7.4, 3.4))
    starts = [s for s in START_LABEL if any(r["start"] == s for r in rows)]
    for s in starts:
        pts = start_points(rows, s)
        xs = [p["size"] for p in pts.values()]
        kw = dict(color=START_COLORS[s], marker="o", ms=3.5, capsize=2.5, lw=1.1, label=START_LABEL[s])
        axes[0].errorbar(xs, [p["residual"][0] for p in pts.values()], yerr=[p["residual"][1] or 0 for p in pts.values()], **kw)
        tts = [(p["size"], p["tts"][0], p["tts"][1]) for p in pts.values() if p["tts"][0] is not None]
        if tts:
            axes[1].errorbar([t[0] for t in tts], [t[1] for t in tts], yerr=[t[2] or 0 for t in tts], **kw)
    if starts:
        axes[0].set_yscale("symlog", linthresh=1e-3)
        axes[0].set_ylim(bottom=0)
        axes[1].set_yscale("log")
        axes[0].legend(fontsize=6.5, framealpha=0.9)
    else:
        empty_note(axes[0])
    axes[0].set_title("(a) residual energy of the reverse anneal's reads", fontsize=8.5)
    axes[0].set_ylabel(r"$(\langle E\rangle - E_{\min}) / E_{\min}$")
    axes[1].set_title("(b) TTS(0.99), 13.3 µs per emulated read (p_s > 0 only)", fontsize=8.5)
    axes[1].set_ylabel("QPU-equivalent µs")
    for ax in axes:
        ax.set_xlabel("problem size (QUBO variables)")
    fig.tight_layout()
    save(fig, directory, "initial_states")
    plt.close(fig)


def figure_schedule(plt, directory, rows):
    fig, ax = plt.subplots(figsize=(4.0, 2.6))
    for name, color, label in (("forward", "#d62728", "forward"), ("reverse", "#1f77b4", "reverse")):
        pts = [(float(r["t_us"]), float(r["s"])) for r in rows if r["schedule"] == name]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], color=color, marker="o", ms=3, lw=1.4,
                    label=f"{label} ({pts[-1][0]:g} µs)")
    ax.set_xlabel("time t (µs)")
    ax.set_ylabel("annealing parameter s")
    ax.set_ylim(-0.03, 1.05)
    ax.legend(loc="lower right", framealpha=0.9)
    fig.tight_layout()
    save(fig, directory, "schedule")
    plt.close(fig)


# ---------------------------------------------------------------- report

def machine_lines():
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return [f"- CPU: {model}, {os.cpu_count()} logical cores (`nproc`), {platform.system()} {platform.release()}"]


def md_table(tag, header, rows):
    lines = [f"<!-- table: {tag} -->", "| " + " | ".join(header) + " |",
             "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines


def render_tables(directory):
    """tag -> markdown lines; what --check compares."""
    tables = {}
    table_rows = read_csv(directory, "table.csv")
    summary = table_summary(table_rows)
    body = []
    for s, v in summary.items():
        paper = PAPER_TABLE.get(s)
        body.append([SOLVER_LABEL.get(s, s), v["runs"], v["reads"] if v["reads"] != "0" else "—",
                     fmt_pm(*v["tasks"]), fmt_pm(*v["rate"]),
                     fmt_pm(paper[1], paper[2]) if paper else "—", fmt_pm(paper[3], paper[4]) if paper else "—",
                     f"{v['fallbacks']:.1f}", f"{v['solve_ms']:.2f}"])
    tables["table1"] = md_table("table1", ["solver", "runs", "reads/period", "completed tasks", "working rate (%)",
                                           "paper: tasks", "paper: rate (%)", "fallbacks/run", "solve ms/period"],
                                body)

    tts_rows = read_csv(directory, "tts.csv")
    exact = tts_points(tts_rows, "exact", "time_to_optimum_wall_us")
    rev_qpu = tts_points(tts_rows, "sqa-reverse", "tts99_qpu_us")
    rev_wall = tts_points(tts_rows, "sqa-reverse", "time_to_optimum_wall_us")
    revp_qpu = tts_points(tts_rows, "sqa-reverse-greedy-paper", "tts99_qpu_us")
    oh_wall = tts_points(tts_rows, "sa-onehot", "time_to_optimum_wall_us")
    sa_wall = tts_points(tts_rows, "sa", "time_to_optimum_wall_us")
    body = []
    for agvs in sorted(set(exact) | set(rev_qpu)):
        def cellof(points):
            p = points.get(agvs)
            if not p:
                return "—"
            text = fmt_pm(p[1], p[2], 0) if p[1] is not None else "—"
            return text + (f" (p_s=0: {p[4]}/{p[5]})" if p[4] else "")
        size = (exact.get(agvs) or rev_qpu.get(agvs))[0]
        n = (exact.get(agvs) or rev_qpu.get(agvs))[5]
        body.append([agvs, f"{size:.1f}", n, cellof(exact), cellof(rev_qpu), cellof(revp_qpu), cellof(rev_wall),
                     cellof(oh_wall), cellof(sa_wall)])
    reads = sorted({(r["solver"], r["reads"]) for r in tts_rows if r["reads"] != "0"})
    tables["tts"] = md_table("tts", ["AGVs", "mean size", "problems", "exact wall µs", "SQA reverse TTS QPU µs",
                                     "SQA reverse from greedy-paper TTS QPU µs", "SQA reverse TTS wall µs", "SA one-hot TTS wall µs", "SA TTS wall µs"], body)
    tables["tts_reads"] = [f"Reads per problem: " + ", ".join(f"{s} {n}" for s, n in reads) if reads else ""]

    res_rows = read_csv(directory, "residual.csv")
    residual_solvers = ("greedy", "greedy-paper", "sqa-forward", "sqa-reverse", "sqa-reverse-greedy-paper")
    pts = {s: residual_points(res_rows, s) for s in residual_solvers}
    body = []
    for agvs in sorted(set().union(*[set(p) for p in pts.values()])):
        some = next(p[agvs] for p in pts.values() if agvs in p)
        row = [agvs, f"{some[0]:.1f}"]
        for s in residual_solvers:
            p = pts[s].get(agvs)
            row.append(f"{fmt_g(p[1])} ± {fmt_g(p[2])}" if p and p[1] is not None else "—")
        body.append(row)
    tables["residual"] = md_table("residual", ["AGVs", "mean size"] + [SOLVER_LABEL[s] for s in residual_solvers], body)

    curve = calibration_curve(read_csv(directory, "calibrate.csv"))
    body = [[f"{r:.2f}", f"{v[0]:.3f}", f"{v[1]:.3f}", f"{v[2]:.3f}", v[3]] for r, v in curve.items()]
    tables["calibrate"] = md_table("calibrate", ["r", "same", "ground", "other", "problems"], body)

    fit = freeze_out_fit(read_csv(directory, "freeze_out.csv"))
    if fit:
        grid, best, residuals = fit
        tables["freeze_out"] = md_table("freeze_out", ["κ", "sweeps/µs", "Σ (same − paper)² over r", "ground peak r",
                                                       "ground share at peak", "same at r = 0.45"],
                                        [[f"{k:g}", f"{s:g}", f"{v['sse']:.3f}", f"{v['peak'][0]:.2f}" if v['peak'][1] > 0 else "—",
                                          f"{v['peak'][1]:.4f}", f"{v['same45']:.3f}" if v['same45'] is not None
                                          else "—"] for (k, s), v in sorted(grid.items(), key=lambda kv: (kv[0][1], kv[0][0]))])
        tables["freeze_out_fit"] = md_table("freeze_out_fit", ["r", "same (fit)", "paper's text", "residual", "ground",
                                                               "other"],
                                            [[f"{r:.2f}", f"{v[0]:.3f}", f"{v[3]:.3f}", f"{v[0] - v[3]:+.3f}",
                                              f"{v[1]:.4f}", f"{v[2]:.3f}"] for r, v in residuals.items()])
    else:
        tables["freeze_out"] = md_table("freeze_out", ["κ", "sweeps/µs", "Σ (same − paper)² over r"], [])
        tables["freeze_out_fit"] = md_table("freeze_out_fit", ["r", "same (fit)", "paper's text", "residual"], [])

    init_rows = read_csv(directory, "initial_states.csv")
    starts = [s for s in START_LABEL if any(r["start"] == s for r in init_rows)]
    points = {s: start_points(init_rows, s) for s in starts}
    sizes = sorted({a for s in starts for a in points[s]})
    body = []
    for agvs in sizes:
        some = next(points[s][agvs] for s in starts if agvs in points[s])
        row = [agvs, f"{some['size']:.1f}", some["n"]]
        for s in starts:
            p = points[s].get(agvs)
            if not p:
                row.append("—")
                continue
            tts = f"{p['tts'][0]:.0f}" if p["tts"][0] is not None else "—"
            row.append(f"{fmt_g(p['start'][0])} → {fmt_g(p['residual'][0])}; {tts}"
                       + (f" (p_s=0: {p['zero']}/{p['n']})" if p["zero"] else ""))
        body.append(row)
    tables["initial_states"] = md_table("initial_states", ["AGVs", "mean size", "problems"] +
                                        [START_LABEL[s] for s in starts], body)
    return tables


def freeze_out_fit(rows):
    """(grid {(kappa, per_us): {sse, peak (r, ground), same45}}, best point, {r: (same, ground, other, paper)})."""
    if not rows:
        return None
    by = defaultdict(lambda: defaultdict(list))
    for r in rows:
        by[(float(r["kappa"]), float(r["sweeps_per_us"]))][float(r["r"])].append(r)
    grid, curves = {}, {}
    for point, by_r in by.items():
        curve = {}
        for rv in sorted(by_r):
            rs = by_r[rv]
            curve[rv] = tuple(statistics.fmean(float(x[k]) for x in rs) for k in ("same", "ground", "other",
                                                                                    "paper_same"))
        sse = sum((v[0] - v[3]) ** 2 for v in curve.values())
        peak = max(curve, key=lambda rv: (curve[rv][1], -rv))
        same45 = next((v[0] for rv, v in curve.items() if abs(rv - 0.45) < 1e-9), None)
        grid[point] = dict(sse=sse, peak=(peak, curve[peak][1]), same45=same45)
        curves[point] = curve
    best = min(grid, key=lambda p: (grid[p]["sse"], p))
    return grid, best, curves[best]


def start_points(rows, start):
    """agvs -> dict(size, n, start (mean, se) residual of the start, residual (mean, se), tts (mean, se), zero)."""
    by = defaultdict(list)
    for r in rows:
        if r["start"] == start:
            by[int(r["agvs"])].append(r)
    out = {}
    for agvs, rs in sorted(by.items()):
        residual = [float(r["residual_energy"]) for r in rs if r["residual_energy"] != ""]
        tts = [float(r["tts99_qpu_us"]) for r in rs if r["tts99_qpu_us"] not in ("", "inf")]
        out[agvs] = dict(size=statistics.fmean(int(r["num_vars"]) for r in rs), n=len(rs),
                         start=mean_se([float(r["start_residual"]) for r in rs]), residual=mean_se(residual),
                         tts=mean_se(tts), zero=sum(1 for r in rs if float(r["p_s"]) == 0))
    return out


def agreement_lines(directory):
    """Plain statements computed from the numbers; no judgement is tuned to the paper."""
    lines = []
    summary = table_summary(read_csv(directory, "table.csv"))

    def tasks(s):
        return summary[s]["tasks"][0] if s in summary else None

    if summary:
        ranked = sorted(summary, key=lambda s: -summary[s]["tasks"][0])
        lines.append("- **Table 1 ranking by completed tasks (ours):** " +
                     " > ".join(f"{SOLVER_LABEL.get(s, s)} ({summary[s]['tasks'][0]:.1f})" for s in ranked) +
                     ". Paper: Gurobi (629.0) > reverse (627.4) > greedy (603.0) > forward (542.1).")
        if tasks("exact") is not None and tasks("greedy") is not None:
            d = tasks("exact") - tasks("greedy")
            verdict = "agrees with" if d > 0 else "differs from"
            lines.append(f"- Exact minus greedy: {d:+.1f} tasks (paper: +26.0): this {verdict} the paper's finding "
                         "that solving the problem beats the greedy plan.")
            rg, re = summary["greedy"]["rate"][0], summary["exact"]["rate"][0]
            verdict = ("agrees with the paper, where the greedy plan also moved more but completed fewer tasks"
                       if rg > re else "differs from the paper, where the greedy plan moved more than Gurobi's")
            lines.append(f"- Working rate greedy {rg:.1f} % vs exact {re:.1f} % (paper: 98.9 vs 97.8): {verdict}.")
        if tasks("sqa-reverse") is not None and tasks("sqa-forward") is not None:
            d = tasks("sqa-reverse") - tasks("sqa-forward")
            verdict = "agrees with" if d > 0 else "differs from"
            lines.append(f"- SQA reverse minus SQA forward: {d:+.1f} tasks (paper, D-Wave: +85.3): {verdict} the "
                         "paper's finding that reverse annealing from the greedy plan beats forward annealing.")
        if tasks("sqa-reverse") is not None and tasks("exact") is not None:
            d = tasks("sqa-reverse") - tasks("exact")
            lines.append(f"- SQA reverse minus exact: {d:+.1f} tasks (paper: −1.6, 'almost the same').")
        reads = {summary[s]["reads"] for s in summary if summary[s]["reads"] != "0"}
        if reads and reads != {"1000"}:
            lines.append(f"- The annealers ran {', '.join(sorted(reads))} reads per period, not the paper's 1000 "
                         "(time budget, see Setup); fewer reads make finding a good plan less likely.")

    tts_rows = read_csv(directory, "tts.csv")
    exact = tts_points(tts_rows, "exact", "time_to_optimum_wall_us")
    rev = tts_points(tts_rows, "sqa-reverse", "tts99_qpu_us")
    if exact and rev:
        small = min(rev)
        e, q = exact.get(small), rev.get(small)
        if e and q and e[1] and q[1]:
            lines.append(f"- TTS at the smallest size ({e[0]:.1f} variables): exact {e[1]:.0f} µs wall-clock vs SQA "
                         f"reverse {q[1]:.1f} µs QPU-equivalent, ratio {e[1] / q[1]:.1f} (paper: about 10×).")
        failing = [(p[0], p[4], p[5]) for a, p in rev.items() if p[4]]
        if failing:
            first = min(failing)
            lines.append(f"- SQA reverse had p_s = 0 (no read at the optimum) first at {first[0]:.1f} variables "
                         f"({first[1]}/{first[2]} problems); sizes with p_s = 0 somewhere: " +
                         ", ".join(f"{s:.0f} ({k}/{n})" for s, k, n in sorted(failing)) +
                         ". Paper: reverse annealing failed above about 100 variables.")
        else:
            lines.append(f"- SQA reverse found the optimum (p_s > 0) on every problem up to "
                         f"{max(p[0] for p in rev.values()):.1f} variables; the paper's D-Wave runs failed above "
                         "about 100 variables.")
        both = [(p[0], exact[a][1], p[1]) for a, p in rev.items() if exact.get(a) and exact[a][1] and p[1]]
        exact_wins = [s for s, e, q in both if e < q]
        rev_wins = [s for s, e, q in both if q <= e]
        lines.append("- Exact wall-clock below SQA reverse QPU-equivalent TTS at sizes " +
                     (", ".join(f"{s:.0f}" for s in exact_wins) or "none") + "; SQA reverse below exact at sizes " +
                     (", ".join(f"{s:.0f}" for s in rev_wins) or "none") +
                     " (paper: reverse faster at small sizes, Gurobi faster as the size grows). The annealer's side is "
                     "emulated: reads needed × the 13.3 µs schedule, not a measured QPU time.")

    res_rows = read_csv(directory, "residual.csv")
    pts = {s: residual_points(res_rows, s) for s in ("greedy", "sqa-forward", "sqa-reverse")}
    if all(pts.values()):
        common = sorted(set(pts["greedy"]) & set(pts["sqa-forward"]) & set(pts["sqa-reverse"]))
        if common:
            worse = [pts["sqa-forward"][a][0] for a in common
                     if pts["sqa-forward"][a][1] is not None and pts["greedy"][a][1] is not None
                     and pts["sqa-forward"][a][1] > pts["greedy"][a][1]]
            lines.append(f"- Residual energy: SQA forward is above the greedy plan at sizes "
                         f"{', '.join(f'{s:.0f}' for s in worse) or 'none'} (paper: forward worse than greedy below "
                         "50 variables).")
            rev_best = all(pts["sqa-reverse"][a][1] is not None and pts["sqa-forward"][a][1] is not None
                           and pts["sqa-reverse"][a][1] <= pts["sqa-forward"][a][1] for a in common)
            lines.append("- SQA reverse has a lower residual energy than SQA forward at every size measured (paper: lower up to 215 "
                         "variables)." if rev_best
                         else "- SQA reverse is not below SQA forward at every size (paper: below up to 215 "
                         "variables, above at 250).")

    curve = calibration_curve(read_csv(directory, "calibrate.csv"))
    if curve:
        peak = calibration_peak(curve)
        rows = read_csv(directory, "calibrate.csv")
        reads = statistics.fmean(float(r["reads"]) for r in rows)
        total = reads * curve[peak][3]
        found = curve[peak][1] * total
        if found < 10:
            lines.append(f"- Calibration: the largest ground-state share is {curve[peak][1]:.4f} (at r = {peak:.2f}), "
                         f"about {found:.0f} of {total:.0f} reads: too few to place a peak (paper: a peak near r = 0.45).")
        else:
            lines.append(f"- Calibration: the ground-state share is largest at r = {peak:.2f} (share "
                         f"{curve[peak][1]:.3f}, about {found:.0f} of {total:.0f} reads); paper: about 0.45.")
    return lines


def runs_lines(directory):
    runs = read_csv(directory, "runs.csv")
    lines = []
    latest = {}
    for r in runs:
        latest[r["experiment"]] = r
    for name in ("table", "tts", "residual", "calibrate", "schedule", "freeze_out", "initial_states"):
        r = latest.get(name)
        done = len(read_csv(directory, f"{name}.csv"))
        if not r:
            lines.append(f"| {name} | {done} | — | not run | | |")
            continue
        total = int(r["jobs"])
        state = "complete" if done >= total else f"**partial: {total - done} rows left**"
        wall = sum(float(x["wall_s"]) for x in runs if x["experiment"] == name)
        lines.append(f"| {name} | {done} / {total} | {r['scale']} | {state} | {wall / 60:.1f} | `{r['settings']}` |")
    return (["<!-- table: runs -->", "| experiment | rows | scale | state | wall min (all invocations) | settings |",
             "|---|---|---|---|---|---|"] + lines)


def commands_lines(directory):
    seen, lines = set(), []
    for r in read_csv(directory, "runs.csv"):
        if r["command"] not in seen:
            seen.add(r["command"])
            lines.append(r["command"])
    seeds = sorted({r["seed"] for r in read_csv(directory, "runs.csv")})
    return lines, seeds


def write_report(directory):
    tables = render_tables(directory)
    commands, seeds = commands_lines(directory)
    out = ["# Reproduction of Haba, Ohzeki & Tanaka (Sci. Rep. 2022): results", "",
           "Generated by `tools/plot_results.py` from the CSV files in this folder (each row is one finished job of "
           "`agvroute experiment`). Every routing problem is the paper's plain one (`Objective::paper`: cost = d*, "
           "H = 3 steps, K = 3 candidate routes per AGV) on the default plant. The D-Wave annealer is emulated by "
           "simulated quantum annealing (SQA, path-integral Monte Carlo with Advantage_system4.1's A(s), B(s)); "
           "the paper's Gurobi is replaced by CBC.", "",
           "## Setup", ""] + machine_lines() + [
           f"- Seeds: {', '.join(seeds) if seeds else '—'} (master seed; every scenario and sampler seed is derived "
           "from it)",
           "- Commands run (in order):", ""] + [f"      {c}" for c in commands] + ["", "What was run:", ""] + \
        runs_lines(directory) + [
        "", "## Table 1: completed tasks and working rate", "",
        "Mean ± sample standard deviation over the runs (same plant, start nodes and task list; only the samplers' "
        "seeds differ). `exact` is CBC with a 10 s limit per period (the paper: Gurobi).", ""] + tables["table1"] + [
        "", "![Table 1 as bars](figures/table.png)", "",
        "## Time to solution vs problem size", "",
        "Problems are taken from greedy-controlled simulations of each fleet size (`per_size` problems, one every "
        "`spacing` periods after `warmup` periods: see the settings above). "
        "exact: CBC wall-clock to a proven optimum. Annealers: TTS(0.99) = t_read ln(0.01)/ln(1 − p_s), with t_read "
        "the wall time of one read here (one core), or for SQA reverse the 13.3 µs QPU anneal time (the paper's "
        "measure). Mean ± standard error over the problems with p_s > 0; `p_s=0: k/n` counts the others. "
        "Paper: reverse annealing about 10× faster than Gurobi at small sizes, slower as size grows, and "
        "failing (p_s = 0) above about 100 variables.", ""] + tables["tts"] + ["", tables["tts_reads"][0], "",
        "![TTS](figures/tts.png)", "",
        "## Residual energy vs problem size", "",
        "(⟨E⟩ − E_min)/E_min over the reads (greedy: its single plan), mean ± standard error over the problems. "
        "Paper: greedy extremely high for large problems; forward above greedy below 50 variables; reverse lowest "
        "up to 215 variables, above forward at 250. (The figure's y axis is logarithmic above 10⁻³ and linear below, "
        "so that a residual energy of 0 shows.)", ""] + tables["residual"] + ["",
        "![Residual energy](figures/residual.png)", "",
        "## Reversal-distance calibration", "",
        "SQA reverse from the greedy plan on nontrivial 20-AGV problems (greedy plan not optimal): mean share of "
        "reads that returned the start (same), a ground state (ground) or another state (other). Paper: ground "
        "share peaks near r = 0.45.", ""] + tables["calibrate"] + ["",
        "![Calibration](figures/calibrate.png)", "",
        "## The freeze-out model fitted to the paper's calibration", "",
        "SQA reverse from the greedy plan with worldline moves attempted at min(1, κ (βA(s)/2)²) and the given "
        "Monte-Carlo sweeps per schedule µs (docs/samplers.md), on a grid of both, on the first calibration "
        "problems (freeze_out.csv; `agvroute experiment calibrate-freeze-out`). The target is the paper's 'same' "
        "share *as its text states it* (the figure is not in our copy of the paper): 0.9 at r = 0.05 ('high'), "
        "falling linearly ('gradually') to 0.1 at r = 0.45 ('small'), 0 from r = 0.55. A reading, not data; the "
        "fit says which constants put the switch from 'same' to 'other' where the paper's text puts it.", ""] + \
        tables["freeze_out"] + ["", "The fit (least Σ (same − paper)²) and its residuals:", ""] + \
        tables["freeze_out_fit"] + ["", "![Freeze-out fit](figures/freeze_out.png)", "",
        "## Reverse annealing from other initial states", "",
        "The same reverse anneal (SQA, r = 0.45, 10 µs pause, the whole problem, same sampler seed) started from "
        "each initial state on the same problems (initial_states.csv; `agvroute experiment initial-states`). "
        "Forward SQA and SA one-hot starts are their lowest read; mean-field and TAP starts are each AGV's route of "
        "largest magnetisation. Each cell: the start's own residual energy (E_start − E_min)/E_min → the mean "
        "residual energy of the reverse anneal's reads; its TTS(0.99) in QPU-equivalent µs (13.3 µs per read, the "
        "start's own cost not included; `p_s=0: k/n` problems with no read at the optimum, left out of the TTS).",
        ""] + tables["initial_states"] + ["", "![Initial states](figures/initial_states.png)", "",
        "## Anneal schedules", "",
        "Forward [[0,0],[20,1]] and the paper's reverse schedule with r = 0.45 and a 10 µs pause (13.3 µs), as "
        "passed to the samplers (schedule.csv).", "", "![Schedules](figures/schedule.png)", "",
        "## Where we agree and where we differ", "",
        "Statements computed from the tables above:", ""] + agreement_lines(directory)
    notes = os.path.join(directory, "notes.md")
    if os.path.exists(notes):
        with open(notes) as f:
            out += ["", f.read().rstrip()]
    text = "\n".join(out) + "\n"
    tmp = os.path.join(directory, "report.md.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(directory, "report.md"))


def extract_table(text, tag):
    lines = text.splitlines()
    marker = f"<!-- table: {tag} -->"
    if marker not in lines:
        return None
    i = lines.index(marker)
    block = [lines[i]]
    for line in lines[i + 1:]:
        if not line.startswith("|"):
            break
        block.append(line)
    return block


def check_report(directory, path=None):
    path = path or os.path.join(directory, "report.md")
    with open(path) as f:
        text = f.read()
    problems = []
    for tag, expected in render_tables(directory).items():
        if not tag.startswith("tts_reads"):
            if extract_table(text, tag) != expected:
                problems.append(f"{path}: table {tag} does not match the CSV files (regenerate the report)")
    # Independent recomputation of Table 1 from table.csv: the mean cells must be these numbers.
    block = extract_table(text, "table1") or []
    cells = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[1:-1]] for line in block[3:]}
    by = defaultdict(list)
    for r in read_csv(directory, "table.csv"):
        start = r.get("start", "")
        by[r["solver"] if start in ("", OWN_START.get(r["solver"], "")) else r["solver"] + "@" + start].append(r)
    for solver, rows in by.items():
        row = cells.get(SOLVER_LABEL.get(solver, solver))
        if row is None:
            problems.append(f"{path}: Table 1 has no row for {solver}")
            continue
        tasks = sum(float(r["completed_tasks"]) for r in rows) / len(rows)
        rate = 100 * sum(float(r["working_rate"]) for r in rows) / len(rows)
        if abs(float(row[3].split("±")[0]) - tasks) > 0.051 or abs(float(row[4].split("±")[0]) - rate) > 0.051:
            problems.append(f"{path}: Table 1 row {solver} says {row[3]} / {row[4]}, table.csv gives "
                            f"{tasks:.2f} / {rate:.2f}")
        if int(row[1]) != len(rows):
            problems.append(f"{path}: Table 1 row {solver} says {row[1]} runs, table.csv has {len(rows)}")
    for line in problems:
        print(line, file=sys.stderr)
    return not problems


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    flags = {a for a in argv if a.startswith("--")}
    if not (len(args) == 1 or (len(args) == 2 and "--check" in flags)) or flags - {"--report", "--check"}:
        print(__doc__, file=sys.stderr)
        return 2
    directory = args[0]
    if not os.path.isdir(directory):
        print(f"plot_results.py: {directory}: not a folder", file=sys.stderr)
        return 2
    if "--check" in flags:
        report = args[1] if len(args) == 2 else os.path.join(directory, "report.md")
        ok = check_report(directory, report)
        print(f"{report} " + ("matches the CSV files" if ok else "does NOT match the CSV files"))
        return 0 if ok else 1
    plt = setup_matplotlib()
    figure_table(plt, directory, table_summary(read_csv(directory, "table.csv")))
    figure_tts(plt, directory, read_csv(directory, "tts.csv"))
    figure_residual(plt, directory, read_csv(directory, "residual.csv"))
    figure_calibrate(plt, directory, read_csv(directory, "calibrate.csv"))
    figure_schedule(plt, directory, read_csv(directory, "schedule.csv"))
    figure_freeze_out(plt, directory, read_csv(directory, "freeze_out.csv"))
    figure_initial_states(plt, directory, read_csv(directory, "initial_states.csv"))
    write_report(directory)
    print(f"figures in {directory}/figures, report in {directory}/report.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
