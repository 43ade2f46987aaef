#!/usr/bin/python3
"""Prints a Markdown table of PySPH peer runs from their summary.json files.

  python3 tools/pysph/table.py results/pysph/*/summary.json

One row per run: the inputs that differ between runs, the cost figures, and the
problem's main metrics (the rest stay in summary.json)."""
import json
import os
import sys

KEY_METRICS = {
    "plate": ["period", "period_err", "amplitude_decay", "cycles"],
    "rings": ["ke_initial", "ke_end", "separated", "t_separation", "ke_recovery", "ke_min", "intact"],
    "taylor2d": ["final_length_mm", "final_length", "face_width_mm", "face_width", "face_width_2dx_mm",
                 "ke_fraction_end", "t_ke_min", "length_at_ke_min_mm", "face_width_at_ke_min_mm"],
    "hvi": ["stable", "completed", "max_speed_ratio", "energy_drift", "perforated", "hole_diameter_mm"],
}


def fmt(v):
    if isinstance(v, float):
        return "%.4g" % v
    return "-" if v is None else str(v)


def main(paths):
    print("| run | dx [m] | dt [s] | tf [s] | steps | particles | threads | wall [s] | CPU [s] | "
          "particle-steps/s | metrics | status |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for p in paths:
        with open(p) as f:
            s = json.load(f)
        q = s["parameters"]
        m = s["metrics"]
        metrics = ", ".join("%s %s" % (k, fmt(m.get(k))) for k in KEY_METRICS[s["problem"]] if k in m)
        print("| %s | %s | %s | %s | %d | %d | %d | %.1f | %.1f | %.4g | %s | %s |" % (
            os.path.basename(os.path.dirname(os.path.abspath(p))), fmt(q["dx"]), fmt(q["dt"]),
            fmt(q["tf"]), s["steps"], s["particles"], s["threads"], s["wall_time_s"],
            s["cpu_time_s"], s["particle_steps_per_second"], metrics, s["status"]))


if __name__ == "__main__":
    main(sys.argv[1:])
