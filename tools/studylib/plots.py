"""The study's pictures: error against CPU time with the Pareto front, and the
history (KE, tip) of every option on one plot."""
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .problems import OPTIONS  # noqa: E402
from .report import finite, pareto, read_series, res_text, series_file  # noqa: E402

COLOURS = {k: c for (k, _, _), c in zip(OPTIONS, ["#7f7f7f", "#1f77b4", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd",
                                                       "#8c564b", "#e377c2", "#17becf", "#bcbd22"])}
VARIANT_MARKERS = ["o", "s", "^", "D", "v", "P"]


def pareto_plot(path, problem, rows, peers):
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    variants = sorted({r["variant"] for r in rows})
    marker = {v: VARIANT_MARKERS[i % len(VARIANT_MARKERS)] for i, v in enumerate(variants)}
    pts, seen = [], set()
    for r in rows:
        if not (finite(r["error"]) and r["error"] > 0 and finite(r["cpu_s"]) and r["cpu_s"] > 0):
            continue
        label = r["option_label"] + (f" [{r['variant']}]" if r["variant"] else "")
        ax.scatter(r["cpu_s"], r["error"], color=COLOURS[r["option"]], marker=marker[r["variant"]], s=42,
                   label=None if label in seen else label, zorder=3, edgecolors="k", linewidths=0.4)
        seen.add(label)
        ax.annotate(res_text(problem, r["res"]).replace("dx = ", ""), (r["cpu_s"], r["error"]), fontsize=6,
                    xytext=(3, 3), textcoords="offset points", color="0.35")
        pts.append((r["cpu_s"], r["error"]))
    for p in peers:
        if finite(p.get("error")) and p["error"] > 0 and finite(p.get("cpu_scaled")):
            ax.scatter(p["cpu_scaled"], p["error"], color="k", marker="*", s=130, zorder=4,
                       label=None if "PySPH" in seen else "PySPH (peer), CPU scaled to the same simulated time")
            seen.add("PySPH")
            ax.annotate(res_text(problem, p["res"]).replace("dx = ", ""), (p["cpu_scaled"], p["error"]), fontsize=6,
                        xytext=(4, -8), textcoords="offset points")
            pts.append((p["cpu_scaled"], p["error"]))
    if pts:
        front = [pts[i] for i in pareto(pts)]
        # staircase: each front point holds until the next, cheaper-but-worse one
        xs, ys = [], []
        for i, (x, y) in enumerate(front):
            if i:
                xs.append(x)
                ys.append(front[i - 1][1])
            xs.append(x)
            ys.append(y)
        ax.plot(xs, ys, color="k", lw=1.0, ls="--", zorder=2, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
    else:
        ax.text(0.5, 0.5, "no run with a non-zero error", transform=ax.transAxes, ha="center")
    ax.set_xlabel("CPU time of the run [s] (one thread: wall time on an idle core)")
    ax.set_ylabel(f"error of {problem.quantity}")
    ref = "against the finest run of each option" if problem.reference is None else "against the analytic value"
    ax.set_title(f"{problem.title}: error {ref}", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def thin(t, v, n=400):
    step = max(1, len(t) // n)
    idx = list(range(0, len(t), step))
    if idx[-1] != len(t) - 1:
        idx.append(len(t) - 1)
    return [t[i] for i in idx], [v[i] for i in idx]


def history_curves(problem, rows, res, csv_path):
    """(row, t, v) per option at resolution res, from the runs' series files;
    thinned copies go to csv_path, and are read back from it for runs whose
    series file is gone (the committed results keep only the summaries)."""
    series, _, normalise = problem.history
    saved = {}
    if os.path.exists(csv_path):
        with open(csv_path) as f:
            for rec in csv.DictReader(f):
                saved.setdefault((rec["option"], rec["variant"]), ([], []))
                saved[(rec["option"], rec["variant"])][0].append(float(rec["t"]))
                saved[(rec["option"], rec["variant"])][1].append(float(rec["value"]))
    curves = []
    for r in rows:
        if r["res"] != res or not r["ok"]:
            continue
        f = series_file(r["dir"])
        t, v = read_series(f, series) if f else ([], [])
        if t:
            if normalise and v[0]:
                v = [x / v[0] for x in v]
            t, v = thin(t, v)
        else:
            t, v = saved.get((r["option"], r["variant"]), ([], []))
        if t:
            curves.append((r, t, v))
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["option", "variant", "t", "value"])
        for r, t, v in curves:
            w.writerows([r["option"], r["variant"], a, b] for a, b in zip(t, v))
    return curves


def history_plot(path, problem, rows):
    _, ylabel, _ = problem.history
    res = problem.history_res if problem.history_res in {r["res"] for r in rows} else min(rows, key=lambda r: r["dx"])["res"]
    curves = history_curves(problem, rows, res, os.path.join(os.path.dirname(path), "history.csv"))
    if not curves:
        return False
    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    xlabel = "t [s]"
    for r, t, v in curves:
        m = r["metrics"]
        if "contact_time_exact_us" in m:
            t, xlabel = [x * 1e6 / m["contact_time_exact_us"] for x in t], "t / (2L/c0)"
        elif "period_exact_s" in m:
            t, xlabel = [x / m["period_exact_s"] for x in t], "t / T (thin-plate period)"
        err = f", error {r['error']:.3g}" if finite(r["error"]) else ""
        ax.plot(t, v, color=COLOURS[r["option"]], ls="-" if not r["variant"] else ":", lw=1.1,
                label=r["option_label"] + (f" [{r['variant']}]" if r["variant"] else "") + err)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(f"{problem.title}, {res_text(problem, res)}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True
