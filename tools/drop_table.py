#!/usr/bin/python3
"""decks/drop.lua (an elastic rod, disc or sphere dropped on a wall) with
every dissipation option, in 1-D, 2-D and 3-D, at the deck's resolution
(10 particles per radius), from two start offsets, and over resolution
(n = 5 to 80 in 1-D, against the mass-spring chain of tools/chain_rebound.py;
10 to 80 in 2-D with the smoothing lengths and lattices that change the
result; 10 and 20 in 3-D): writes OUT/table.md (the figures docs/contact.md
quotes) and OUT/runs.json.

  python3 tools/drop_table.py [--exe build/sphlua] [--out results/drop] [--jobs 2] [--dims 1,2,3]

(the 3-D runs at n = 20 take some 6 CPU minutes each, the 2-D at n = 80 one)

A run whose summary.json exists is not run again (--force reruns)."""
import argparse
import json
import os
import math
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chain_rebound import rebound as chain_rebound  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OPTIONS = [
    ("AV off", ["av=false"]),
    ("AV", ["av=true"]),
    ("AV, shock switch", ["av=true", "switch=shock"]),
    ("AV, Morris-Monaghan switch", ["av=true", "switch=morris-monaghan"]),
    ("AV, Balsara switch", ["av=true", "switch=balsara"]),
    ("AV + correction (paper)", ["av=true", "correction=shaw-reid", "form=paper", "limiter=none"]),
    ("AV + correction, conservative", ["av=true", "correction=shaw-reid", "form=conservative", "limiter=none"]),
]
COLUMNS = [("ke_recovery", "KE rigid", "{:.4f}"), ("ke_total_recovery", "KE flight mean", "{:.4f}"),
           ("rebound_velocity_err", "rebound v err", "{:+.4f}"), ("contact_time_err", "contact time err", "{:+.4f}"),
           ("energy_drift_max", "energy drift", "{:.1e}"), ("min_internal_energy_J", "min IE [J]", "{:.2g}"),
           ("min_specific_internal_energy", "min e [J/kg]", "{:.3g}"), ("released", "released", "{:.0f}")]
# the resolution study: per dimension, the variants and the resolutions
SWEEP_1D = [5, 10, 20, 40, 80]
SWEEP = {
    1: [("AV off", ["av=false"], SWEEP_1D),
        ("AV off, hdx = 1 (nearest neighbours only)", ["av=false", "hdx=1.0"], SWEEP_1D),
        ("AV, shock switch", ["av=true", "switch=shock"], SWEEP_1D)],
    2: [("AV off", ["av=false"], [10, 20, 40, 80]),
        ("AV, shock switch", ["av=true", "switch=shock"], [10, 20, 40]),
        ("AV off, hdx = 2", ["av=false", "hdx=2.0"], [10, 20, 40, 80]),
        ("AV, shock switch, hdx = 2", ["av=true", "switch=shock", "hdx=2.0"], [10, 20, 40, 80]),
        ("AV, alpha = beta = 1", ["av=true"], [10, 20, 40]),
        ("AV off, shells lattice", ["av=false", "lattice=shells"], [10, 20, 40]),
        ("AV off, v0 = 0.5 m/s", ["av=false", "v0=0.5"], [10, 20, 40])],
    3: [("AV off", ["av=false"], [10, 20]),
        ("AV off, shells lattice", ["av=false", "lattice=shells"], [10]),
        ("AV off, v0 = 0.5 m/s", ["av=false", "v0=0.5"], [10])],
}
SWEEP_COLUMNS = [("ke_recovery", "KE rigid", "{:.4f}"), ("vibration_particle_scale", "vibration KE below 2 dx", "{:.4f}"),
                 ("contact_time_err", "contact time err", "{:+.4f}"), ("energy_drift_max", "energy drift", "{:.1e}")]


def run(exe, out, args, force):
    d = os.path.join(out, "runs", "_".join(x.replace("=", "-") for x in args))
    summary = os.path.join(d, "summary.json")
    if force or not os.path.exists(summary):
        cmd = [exe, os.path.join(ROOT, "decks", "drop.lua"), *args, "snapshots=1", "--threads", "1", "--out", d]
        print("+", " ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(summary) as f:
        return json.load(f)


def order(n0, loss0, n1, loss1):
    """Observed order of the loss 1 - KE rigid between two resolutions."""
    if loss0 <= 0 or loss1 <= 0:
        return float("nan")
    return math.log(loss0 / loss1) / math.log(n1 / n0)


def sweep_section(dims, sweep, results):
    lines = ["", "## Resolution: where the rigid-body kinetic energy goes", "",
             "n: particles per radius (1-D: per half length, the rod has 2 n particles). loss = 1 - KE rigid; "
             "order: log(loss ratio) / log(n ratio) against the previous row; vibration KE below 2 dx: the "
             "vibration's kinetic energy at the end that is not the mean motion of cells of 2 dx (a "
             "particle-scale mode), over the impact's kinetic energy. 1-D: the chain is a mass-spring chain of "
             "the same 2 n masses striking the wall by the mirror's law (`tools/chain_rebound.py`): what a "
             "particle discretisation with nearest-neighbour springs keeps as vibration, the step wave's "
             "dispersion."]
    header = "| variant | n | " + " | ".join(c[1] for c in SWEEP_COLUMNS) + " | loss | order | steps | command |"
    rule = "|---|---|" + "---|" * (len(SWEEP_COLUMNS) + 4)
    for dim in dims:
        rows = [(j, s) for j, s in zip(sweep, results) if j[0] == dim]
        lines += ["", f"### dim = {dim}", "", header, rule]
        last = {}
        for (d, label, n, args), s in rows:
            m = s["metrics"]
            loss = 1 - m["ke_recovery"]
            prev = last.get(label)
            p = order(prev[0], prev[1], n, loss) if prev else float("nan")
            last[label] = (n, loss)
            vals = " | ".join(fmt.format(m[k]) if k in m else "-" for k, _, fmt in SWEEP_COLUMNS)
            ptxt = "-" if math.isnan(p) else f"{p:.2f}"
            lines.append(f"| {label} | {n} | {vals} | {loss:.4f} | {ptxt} | {s['steps']} | "
                         f"`sphlua decks/drop.lua {' '.join(args)}` |")
        if dim == 1:
            lines += ["", "| chain of 2 n masses | n | KE rigid | loss | order | contact time / (2 L / c) |",
                      "|---|---|---|---|---|---|"]
            prev = None
            for n in SWEEP_1D + [160, 320]:
                ke, tc = chain_rebound(2 * n)
                p = order(prev[0], prev[1], n, 1 - ke) if prev else float("nan")
                prev = (n, 1 - ke)
                lines.append(f"| mirror wall (stiffness 2 k) | {n} | {ke:.4f} | {1 - ke:.4f} | "
                             f"{'-' if math.isnan(p) else f'{p:.2f}'} | {tc:.4f} |")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "sphlua"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "drop"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--dims", default="1,2,3")
    ap.add_argument("--force", action="store_true")
    a = ap.parse_args()
    dims = [int(d) for d in a.dims.split(",")]
    jobs = []  # (section, label, args)
    for dim in dims:
        for label, extra in OPTIONS:
            jobs.append((f"options, dim = {dim}, n = 10", label, [f"dim={dim}", *extra]))
        for label, extra in [OPTIONS[0], OPTIONS[2]]:
            jobs.append((f"start offset, dim = {dim}, n = 10", f"{label}, offset 1.0", [f"dim={dim}", *extra, "offset=1.0"]))
    sweep = []  # (dim, label, n, args)
    for dim in dims:
        for label, extra, ns in SWEEP[dim]:
            for n in ns:
                args = [f"dim={dim}", *extra] if n == 10 else [f"dim={dim}", f"n={n}", *extra]
                sweep.append((dim, label, n, args))
    with ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda j: run(a.exe, a.out, j[2], a.force), jobs))
        sweep_results = list(pool.map(lambda j: run(a.exe, a.out, j[3], a.force), sweep))
    lines = ["# An elastic body dropped on a compression-only wall", "",
             "Generated by `tools/drop_table.py` from `decks/drop.lua` (rubber-like E = 10 MPa, nu = 0.3, "
             "rho0 = 1000 kg/m^3, v0 = 2 m/s, R = 10 mm; 1-D: a rod of half-length R, end-on). "
             "KE rigid: the body's rigid-body kinetic energy after the release over the impact's (the "
             "restitution squared); KE flight mean: its whole kinetic energy (rigid and vibration) averaged "
             "over the free flight after the release; contact time against 2 L / c0 (rod) or Hertz (disc: "
             "line contact, sphere: point contact); energy drift: max |E / E0 - 1| over the run; min IE: the "
             "body's internal energy at its lowest; min e: the lowest specific internal energy of any "
             "particle.", ""]
    section = None
    header = "| run | " + " | ".join(c[1] for c in COLUMNS) + " | steps | command |"
    rule = "|---|" + "---|" * (len(COLUMNS) + 2)
    base = {}
    for (sec, label, args), s in zip(jobs, results):
        if sec != section:
            lines += ["", f"## {sec}", "", header, rule]
            section = sec
        m = s["metrics"]
        vals = " | ".join(fmt.format(m[k]) for k, _, fmt in COLUMNS)
        lines.append(f"| {label} | {vals} | {s['steps']} | `sphlua decks/drop.lua {' '.join(args)}` |")
        base[" ".join(args)] = m
    lines += ["", "## Start offset: rebound velocity, offset 1.0 against 0.5", "",
              "| dim | option | v(0.5) | v(1.0) | relative difference |", "|---|---|---|---|---|"]
    for dim in dims:
        for label, extra in [OPTIONS[0], OPTIONS[2]]:
            v0 = base[" ".join([f"dim={dim}", *extra])]["rebound_velocity"]
            v1 = base[" ".join([f"dim={dim}", *extra, "offset=1.0"])]["rebound_velocity"]
            lines.append(f"| {dim} | {label} | {v0:.5f} | {v1:.5f} | {v1 / v0 - 1:+.2e} |")
    lines += sweep_section(dims, sweep, sweep_results)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, "runs.json"), "w") as f:
        json.dump([{"section": j[0], "label": j[1], "args": j[2], "metrics": s["metrics"], "steps": s["steps"]}
                   for j, s in zip(jobs, results)] +
                  [{"section": f"resolution, dim = {j[0]}", "label": j[1], "n": j[2], "args": j[3],
                    "metrics": s["metrics"], "steps": s["steps"]} for j, s in zip(sweep, sweep_results)], f, indent=1)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
