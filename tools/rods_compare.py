#!/usr/bin/python3
"""P1 side by side: runs decks/rods.lua with AV off, AV alone and AV + the
Shaw-Reid correction, then writes a Markdown table of the metrics and one PNG
with the three kinetic-energy histories.

  python3 tools/rods_compare.py [--exe build/sphlua] [--out results/rods] [name=value ...]

Extra name=value arguments are passed to every run (e.g. n=400 alpha=2).
tools/study.py supersedes it (P1 over four resolutions and every option, with
errors, costs and convergence orders: results/study/P1); this script stays for
the single-resolution table and plot in results/rods/."""
import argparse
import json
import os
import subprocess
import sys

from sphlua_run import read_series

VARIANTS = [
    ("AV off", ["av=false"]),
    ("AV (alpha = beta = 1)", ["correction=off"]),
    ("AV + Shaw-Reid correction, no limiter", ["correction=shaw-reid", "limiter=none"]),
    ("AV + correction, Shepard form, no limiter", ["correction=shaw-reid", "form=shepard", "limiter=none"]),
    ("AV + correction, conservative form, no limiter", ["correction=shaw-reid", "form=conservative", "limiter=none"]),
    ("AV + limited correction (the default)", ["correction=shaw-reid"]),
    ("AV + limited correction, conservative form", ["correction=shaw-reid", "form=conservative"]),
    ("AV with Morris-Monaghan switch", ["correction=off", "switch=morris-monaghan"]),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default="build/sphlua")
    ap.add_argument("--deck", default="decks/rods.lua")
    ap.add_argument("--out", default="results/rods")
    ap.add_argument("params", nargs="*")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for label, extra in VARIANTS:
        run_dir = os.path.join(a.out, "runs", "_".join(x.replace("=", "-") for x in extra))
        cmd = [a.exe, a.deck, *extra, *a.params, "--out", run_dir]
        print("+", " ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(run_dir, "summary.json")) as f:
            s = json.load(f)
        t, ke = read_series(os.path.join(run_dir, "rods_series.csv"), "ke")
        rows.append((label, " ".join(extra + a.params), s, t, ke))

    m = lambda s, k: s["metrics"][k]
    lines = ["| option | ke_recovery | contact_time_err | rebound_velocity_err | peak_stress_err | energy_drift_max | steps | wall time [s] | command |",
             "|---|---|---|---|---|---|---|---|---|"]
    for label, args, s, _, _ in rows:
        lines.append(f"| {label} | {m(s, 'ke_recovery'):.4f} | {m(s, 'contact_time_err'):+.4f} | "
                     f"{m(s, 'rebound_velocity_err'):.4f} | {m(s, 'peak_stress_err'):+.4f} | "
                     f"{m(s, 'energy_drift_max'):.1e} | {s['steps']} | "
                     f"{s['wall_time_s']:.3f} | `sphlua {a.deck} {args}` |")
    table = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(table)
    print(table)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2))
    s0 = rows[0][2]
    tc = m(s0, "contact_time_exact_us")
    for label, _, s, t, ke in rows:
        ax.plot([x * 1e6 / tc for x in t], [k / ke[0] for k in ke],
                label=f"{label}: recovery {m(s, 'ke_recovery'):.3f}")
    ax.axvline(1.0, color="grey", lw=0.8, ls="--")
    ax.set_xlabel("t / (2L/c0)")
    ax.set_ylabel("kinetic energy / initial")
    ax.set_title(f"P1 elastic rods, {s0['particles'] // 2} particles per rod")
    ax.legend(loc="lower left", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    png = os.path.join(a.out, "ke_history.png")
    fig.savefig(png, dpi=130)
    print("wrote", png)


if __name__ == "__main__":
    sys.exit(main())
