#!/usr/bin/python3
"""How much the 2-D Taylor bar (decks/taylor2d.lua) depends on its lattice:
final length and face width with the lattice rotated by 0, 30 and 45 degrees
(square, and hexagonal), at the deck's default dx and at half of it.

  tools/lattice_taylor.py [--exe build/sphlua] [--out results/lattice_rotation]
                          [--jobs 2] [--kinds square,hexagonal] [--rotations 0,30,45]
                          [--dx 0.000384848,0.000192424] [name=value ...]

Writes OUT/runs.csv (one row per run) and OUT/table.md: each run's
final_length (L / L0) and face_width (face / W0, the deck's metric: the width
of the particles within 1.5 dx of the lowest one), their differences from
the square, unrotated lattice at the same dx, and the width of the particles
within 1, 2 and 3 dx of the wall (from the last snapshot, kept in
OUT/runs/<name>/shape.json). Runs live in OUT/runs/<name>/ (a run with a
summary.json and shape.json is not run again; snapshots are not kept in
git). Extra name=value arguments go to every run."""
import argparse
import csv
import json
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import sphlua_run

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = "decks/taylor2d.lua"  # run from ROOT: summary.json names the deck relative to the tree


BANDS = (1, 2, 3)


def band_widths(d, dx, w0):
    """Width / W0 of the particles within k dx of the wall (y = 0), from the last snapshot."""
    import glob

    import h5py
    import numpy as np
    last = sorted(glob.glob(os.path.join(d, "taylor2d_snapshots", "*.h5")))[-1]
    with h5py.File(last, "r") as f:
        x = np.array(f["x"]).reshape(-1, 2)
    out = {}
    for k in BANDS:
        sel = x[:, 1] < k * dx
        out[f"width_{k}dx"] = float((x[sel, 0].max() - x[sel, 0].min() + dx) / w0) if sel.any() else None
    return out


def run_one(exe, out, kind, rot, dx, extra):
    name = f"{kind}_rot{rot:g}_dx{dx:g}"
    d = os.path.join(out, "runs", name)
    summary = os.path.join(d, "summary.json")
    args = [exe, DECK, f"lattice={kind}", f"rotation={rot:g}", f"dx={dx!r}", "snapshots=1", *extra, "--out", d]
    shape = os.path.join(d, "shape.json")
    have_snapshot = os.path.isdir(os.path.join(d, "taylor2d_snapshots"))
    if not os.path.exists(summary) or not (os.path.exists(shape) or have_snapshot):
        t0 = time.time()
        try:
            # one engine thread a run: the runs go side by side (--jobs), and
            # OpenMP threads spinning on a shared core make a run many times slower
            sphlua_run.run_deck(exe, DECK, out=d, extra=args[2:-2], env={"OMP_NUM_THREADS": "1"})
        except sphlua_run.RunFailed as e:
            return {"name": name, "kind": kind, "rotation": rot, "dx": dx, "ok": False,
                    "error": e.output.strip().splitlines()[-1:], "command": " ".join(args[1:])}
        print(f"  {name}: {time.time() - t0:.0f} s", flush=True)
    with open(summary) as f:
        s = json.load(f)
    m = s["metrics"]
    if not os.path.exists(shape):
        w0 = m["face_width_mm"] / m["face_width"] * 1e-3  # the deck's W0 (nx dx)
        with open(shape, "w") as f:
            json.dump(band_widths(d, dx, w0), f, indent=1)
    with open(shape) as f:
        bands = json.load(f)
    return {**bands, "name": name, "kind": kind, "rotation": rot, "dx": dx, "ok": True, "particles": s["particles"],
            "steps": s["steps"], "final_length": m["final_length"], "face_width": m["face_width"],
            "final_length_mm": m["final_length_mm"], "face_width_mm": m["face_width_mm"],
            "ke_fraction_final": m["ke_fraction_final"], "wall_s": s["wall_time_s"],
            "command": "sphlua decks/taylor2d.lua " + " ".join(a for a in args[2:-2])}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "sphlua"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "lattice_rotation"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--kinds", default="square,hexagonal")
    ap.add_argument("--rotations", default="0,30,45")
    ap.add_argument("--dx", default="0.000384848,0.000192424")
    a, extra = ap.parse_known_args(argv)
    a.exe, a.out = os.path.abspath(a.exe), os.path.abspath(a.out)  # the runs start in ROOT
    kinds = a.kinds.split(",")
    rots = [float(r) for r in a.rotations.split(",")]
    dxs = [float(x) for x in a.dx.split(",")]
    jobs = [(k, r, dx) for dx in dxs for k in kinds for r in rots]
    os.makedirs(a.out, exist_ok=True)
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        rows = list(pool.map(lambda j: run_one(a.exe, a.out, *j, extra), jobs))
    base = {r["dx"]: r for r in rows if r["ok"] and r["kind"] == "square" and r["rotation"] == 0}
    for r in rows:
        b = base.get(r["dx"])
        if r["ok"] and b:
            r["length_diff"] = r["final_length"] / b["final_length"] - 1
            r["face_diff"] = r["face_width"] / b["face_width"] - 1
    cols = ["name", "kind", "rotation", "dx", "ok", "particles", "steps", "final_length", "face_width",
            "final_length_mm", "face_width_mm", "length_diff", "face_diff",
            *[f"width_{k}dx" for k in BANDS], "ke_fraction_final", "wall_s", "command"]
    with open(os.path.join(a.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    L = ["# 2-D Taylor bar: the lattice's orientation", "",
         f"Made by `tools/lattice_taylor.py` on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}"
         + (f" (extra: {' '.join(extra)})" if extra else "") + ". decks/taylor2d.lua, AV + correction "
         "(the deck's defaults), run to rest (t_end = 80 us). final_length = L / L0, face_width = face / W0 "
         "(the particles within 1.5 dx of the lowest); differences against the square, unrotated lattice "
         "at the same dx. Target: within 1 % in length and 3 % in face width at the default dx, closer "
         "when refined.", "",
         "| lattice | rotation [deg] | dx [mm] | particles | L / L0 | face / W0 | length vs square 0 | face vs square 0 | "
         + " | ".join(f"width y < {k} dx" for k in BANDS) + " |",
         "|---|---|---|---|---|---|---|---|" + "---|" * len(BANDS)]
    for r in rows:
        if not r["ok"]:
            L.append(f"| {r['kind']} | {r['rotation']:g} | {r['dx'] * 1e3:.4g} | failed: {r['error']} | | | | |"
                     + " |" * len(BANDS))
            continue
        ld = f"{100 * r['length_diff']:+.2f} %" if "length_diff" in r else "-"
        fd = f"{100 * r['face_diff']:+.2f} %" if "face_diff" in r else "-"
        bw = " | ".join(f"{r[f'width_{k}dx']:.3f}" if r.get(f"width_{k}dx") else "-" for k in BANDS)
        L.append(f"| {r['kind']} | {r['rotation']:g} | {r['dx'] * 1e3:.4g} | {r['particles']} | "
                 f"{r['final_length']:.4f} | {r['face_width']:.4f} | {ld} | {fd} | {bw} |")
    L += ["", "Largest difference from the square, unrotated lattice, over the other lattices:", "",
          "| dx [mm] | runs | length | face |", "|---|---|---|---|"]
    for dx in dxs:
        d = [r for r in rows if r["dx"] == dx and "length_diff" in r and not (r["kind"] == "square" and r["rotation"] == 0)]
        if d:
            L.append(f"| {dx * 1e3:.4g} | {len(d)} | {100 * max(abs(r['length_diff']) for r in d):.2f} % | "
                     f"{100 * max(abs(r['face_diff']) for r in d):.2f} % |")
    L += ["", "Commands:", ""] + [f"    {r['command']}" for r in rows]
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print(f"wrote {a.out}/table.md and runs.csv")
    return 0 if all(r["ok"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
