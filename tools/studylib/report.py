"""Turns a problem's runs into rows with errors, the convergence orders, the
Pareto front and the comparisons (correction against AV alone, sphlua
against the peer), and writes runs.csv and table.md."""
import csv
import glob
import math
import os
import re

from sphlua_run import read_series, series_file  # noqa: F401 (plots.py takes them from here)

from .problems import OPTION_LABEL, OPTIONS

OPTION_ORDER = {k: i for i, (k, _, _) in enumerate(OPTIONS)}


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def g(x, digits=4):
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if not math.isfinite(x):
            return str(x)
        return f"{x:.{digits}g}"
    return str(x)


def pct(x):
    return f"{100 * x:.1f} %" if finite(x) and x > 0 else "-"


def error_of(problem, q, ref):
    if not finite(q) or not finite(ref):
        return None
    if problem.error_kind == "abs":
        return abs(q - ref)
    return abs(q / ref - 1) if ref != 0 else None


def deck_relative(message):
    """An error message's deck path as the tree names it (decks/X.lua), not
    the absolute path of the checkout that ran it."""
    return re.sub(r"/\S*/(decks/[\w.-]+\.lua)", r"\1", message)


def build_rows(problem, runs):
    """One dict per run: the metrics, the error against the reference, the costs."""
    rows = []
    for r in runs:
        s = r.summary or {}
        ok = r.returncode == 0 and s.get("status") == "ok"
        m = dict(s.get("metrics", {}))
        for name, f in problem.derived.items():
            try:
                v = f(m, s.get("parameters", {}))
            except (KeyError, ZeroDivisionError, TypeError):
                v = None
            if v is not None:
                m[name] = v
        wall = s.get("wall_time_s")
        passes = s.get("pass_time_s", {}) or {}
        row = {"problem": problem.key, "option": r.option, "option_label": OPTION_LABEL[r.option],
               "variant": r.variant_text, "res": r.res, "dx": problem.dx(r.res, r.params),
               "ok": ok, "status": ("ok" if ok else deck_relative(s.get("error") or f"exit {r.returncode}")).splitlines()[0][:120],
               "particles": s.get("particles"), "steps": s.get("steps"), "wall_s": wall, "cpu_s": r.cpu_s,
               "psps_wall": s.get("particle_steps_per_second"),
               "psps_cpu": (s["particles"] * s["steps"] / r.cpu_s) if ok and r.cpu_s else None,
               "pairs_per_s": s.get("pair_interactions_per_second"),
               "metrics": m, "passes": passes, "metrics_t_final": s.get("t_final") if ok else None, "quantity": m.get(problem.quantity) if ok else None,
               "dir": r.dir, "params": r.params, "cached": r.cached,
               "correction_share": (passes.get("correction", 0.0) / wall) if ok and wall else None}
        rows.append(row)
    # references
    finest_dx = min((r["dx"] for r in rows if r["ok"]), default=0.0)
    by_series = {}
    for row in rows:
        by_series.setdefault((row["option"], row["variant"]), []).append(row)
    for row in rows:
        ref, kind = None, ""
        if isinstance(problem.reference, (int, float)):
            ref, kind = float(problem.reference), "analytic"
        elif isinstance(problem.reference, str) and problem.reference.startswith("metric:"):
            ref, kind = row["metrics"].get(problem.reference[7:]), "analytic"
        else:
            # Only a series that reaches the study's finest resolution has a
            # reference comparable with the others' (an error against a coarser
            # run would look small because that reference is poor).
            kind = "finest run"
            good = [x for x in by_series[(row["option"], row["variant"])] if x["ok"] and finite(x["quantity"])]
            if good:
                finest = min(good, key=lambda x: x["dx"])
                if finest["dx"] <= finest_dx * (1 + 1e-9):
                    ref = finest["quantity"]
                    row["is_reference"] = finest is row
                else:
                    row["no_reference"] = True
        row["reference"], row["reference_kind"] = ref, kind
        row["error"] = None if row.get("is_reference") else (error_of(problem, row["quantity"], ref) if row["ok"] else None)
    rows.sort(key=lambda x: (-x["dx"], OPTION_ORDER[x["option"]], x["variant"]))
    return rows


def three_solution_order(rs):
    """Observed order from the three finest solutions q1 (coarse), q2, q3 at a
    constant refinement ratio: p = log(|q1 - q2| / |q2 - q3|) / log(ratio),
    which needs no reference; None when the ratios differ or q stalls."""
    good = sorted([r for r in rs if r["ok"] and finite(r["quantity"])], key=lambda r: -r["dx"])[-3:]
    if len(good) < 3:
        return None
    (d1, q1), (d2, q2), (d3, q3) = [(r["dx"], r["quantity"]) for r in good]
    ratio = d1 / d2
    if abs(d2 / d3 / ratio - 1) > 0.02 or q2 == q3 or q1 == q2 or (q1 - q2) * (q2 - q3) < 0:
        return None  # uneven ratios, a stall, or an oscillation: no order
    return math.log(abs(q1 - q2) / abs(q2 - q3)) / math.log(ratio)


def convergence(rows):
    """Observed order per (option, variant): least-squares slope of log error
    against log dx, with the local orders between successive resolutions, and
    the three-solution order that needs no reference."""
    out = []
    series = {}
    for r in rows:
        series.setdefault((r["option"], r["variant"]), []).append(r)
    for (opt, var), rs in sorted(series.items(), key=lambda kv: (OPTION_ORDER[kv[0][0]], kv[0][1])):
        pts = sorted([(r["dx"], r["error"]) for r in rs if finite(r["error"]) and r["error"] > 0], reverse=True)
        entry = {"option": opt, "variant": var, "points": pts, "order": None, "local": [], "note": "",
                 # with an analytic reference the error itself gives the order
                 "p3": None if any(r["reference_kind"] == "analytic" for r in rs) else three_solution_order(rs)}
        if len(pts) < 2:
            entry["note"] = "fewer than two resolutions with a non-zero error"
            out.append(entry)
            continue
        xs = [math.log(d) for d, _ in pts]
        ys = [math.log(e) for _, e in pts]
        xm, ym = sum(xs) / len(xs), sum(ys) / len(ys)
        entry["order"] = sum((x - xm) * (y - ym) for x, y in zip(xs, ys)) / sum((x - xm) ** 2 for x in xs)
        entry["local"] = [(ys[i] - ys[i + 1]) / (xs[i] - xs[i + 1]) for i in range(len(xs) - 1)]
        notes = []
        if len(pts) == 2:
            notes.append("two points: the asymptotic range is not checked")
        if any(p < 0 for p in entry["local"]):
            notes.append("the error grows under refinement somewhere: not in the asymptotic range")
        elif len(entry["local"]) >= 2 and max(entry["local"]) - min(entry["local"]) > 0.5:
            notes.append("local orders differ by more than 0.5: not yet in the asymptotic range")
        entry["note"] = "; ".join(notes)
        out.append(entry)
    return out


def pareto(points):
    """Indices of the non-dominated points (cost, error): no other point is
    both cheaper and more accurate."""
    idx = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in idx:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def peer_errors(problem, peers, rows):
    """The peer's error against the same reference, and its CPU time scaled to
    sphlua's simulated time (the peer runs may cover a longer time)."""
    t_ours = sorted(r["metrics_t_final"] for r in rows if finite(r.get("metrics_t_final")))
    t_ours = t_ours[len(t_ours) // 2] if t_ours else None
    for p in peers:
        tf = p.get("t_final")
        p["cpu_scaled"] = p["cpu_s"] * t_ours / tf if finite(p.get("cpu_s")) and finite(tf) and t_ours else p.get("cpu_s")
        p["t_ours"] = t_ours
        ref = None
        if isinstance(problem.reference, (int, float)):
            ref = float(problem.reference)
        elif isinstance(problem.reference, str) and problem.reference.startswith("metric:"):
            same = [r["reference"] for r in rows if finite(r["reference"])]
            ref = same[0] if same else None
        p["reference"] = ref
        p["error"] = error_of(problem, p["quantity"], ref) if ref is not None else None
        p["psps_cpu"] = (p["particles"] * p["steps"] / p["cpu_s"]) if p.get("cpu_s") and p.get("steps") else None


def matched_accuracy(rows, peers):
    """For each peer with an error: the cheapest sphlua run at least as
    accurate, and the CPU-time ratio."""
    out = []
    for p in peers:
        if not finite(p.get("error")) or not finite(p.get("cpu_scaled")):
            continue
        same = next((r for r in rows if r["res"] == p["res"] and r["option"] == "av" and not r["variant"]
                     and r["ok"] and finite(r["cpu_s"])), None)
        entry = {"peer": p, "run": None, "same": same,
                 "same_ratio": p["cpu_scaled"] / same["cpu_s"] if same else None}
        better = [r for r in rows if finite(r["error"]) and r["error"] <= p["error"] and finite(r["cpu_s"])]
        if better:
            entry["run"] = min(better, key=lambda x: x["cpu_s"])
            entry["ratio"] = p["cpu_scaled"] / entry["run"]["cpu_s"]
        out.append(entry)
    return out


def correction_vs_av(rows):
    """Per resolution: each option's error and CPU time over AV alone's (base variants)."""
    out = []
    base = {(r["res"], r["option"]): r for r in rows if not r["variant"] and r["ok"]}
    for (res, opt), r in sorted(base.items(), key=lambda kv: (-kv[1]["dx"], OPTION_ORDER[kv[0][1]])):
        av = base.get((res, "av"))
        if opt in ("av",) or av is None:
            continue
        e = r["error"] / av["error"] if finite(r["error"]) and finite(av["error"]) and av["error"] > 0 else None
        t = r["cpu_s"] / av["cpu_s"] if finite(r["cpu_s"]) and finite(av["cpu_s"]) and av["cpu_s"] > 0 else None
        out.append({"res": res, "dx": r["dx"], "option": opt, "error_ratio": e, "cpu_ratio": t,
                    "steps_ratio": r["steps"] / av["steps"] if r["steps"] and av["steps"] else None,
                    "correction_share": r["correction_share"], "error": r["error"], "av_error": av["error"],
                    "cpu_s": r["cpu_s"], "av_cpu_s": av["cpu_s"]})
    return out


CSV_FIXED = ["problem", "option", "option_label", "variant", "res", "dx", "ok", "status", "particles", "steps",
             "wall_s", "cpu_s", "psps_wall", "psps_cpu", "pairs_per_s", "quantity", "reference", "reference_kind",
             "error", "correction_share"]


def write_csv(path, problem, rows, peers):
    metric_cols = sorted({k for r in rows for k in r["metrics"]})
    pass_cols = sorted({k for r in rows for k in r["passes"]})
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIXED + ["peer", "command"] + ["m_" + k for k in metric_cols] + ["pass_" + k + "_s" for k in pass_cols])
        for r in rows:
            w.writerow([r.get(k) for k in CSV_FIXED] + ["", command_text(problem, r)]
                       + [r["metrics"].get(k) for k in metric_cols] + [r["passes"].get(k) for k in pass_cols])
        for p in peers:
            fake = {"problem": problem.key, "option": "pysph", "option_label": "PySPH " + p["name"], "variant": "",
                    "res": p["res"], "dx": problem.dx(p["res"], {}), "ok": p["status"] == "ok", "status": p["status"],
                    "particles": p["particles"], "steps": p["steps"], "wall_s": p["wall_s"], "cpu_s": p["cpu_s"],
                    "psps_wall": None, "psps_cpu": p["psps_cpu"], "pairs_per_s": None, "quantity": p["quantity"],
                    "reference": p["reference"], "reference_kind": "analytic" if p["reference"] is not None else "",
                    "error": p["error"], "correction_share": None}
            w.writerow([fake.get(k) for k in CSV_FIXED] + [p["source"], p["command"]]
                       + [p["metrics"].get(k) for k in metric_cols] + [None for _ in pass_cols])


def command_text(problem, r):
    skip = set(problem.fixed) | set(problem.quick_fixed)
    args = " ".join(f"{k}={v}" for k, v in sorted(r["params"].items()) if k not in skip)
    return f"sphlua decks/{problem.deck} {args}".strip()


def res_text(problem, res):
    if problem.res_param == "dx":
        return f"dx = {float(res) * 1e3:.3g} mm"
    return f"{problem.res_param} = {res}"


def write_table(path, problem, rows, conv, peers, matched, cmp, quick):
    L = [f"# {problem.title}{' (--quick)' if quick else ''}", ""]
    L.append(f"Deck `decks/{problem.deck}`, resolution parameter `{problem.res_param}`; fixed parameters: "
             + (", ".join(f"`{k}={v}`" for k, v in problem.fixed.items()) or "none")
             + (("; quick: " + ", ".join(f"`{k}={v}`" for k, v in problem.quick_fixed.items())) if quick and problem.quick_fixed else "")
             + ".")
    L.append("")
    L.append(f"**Error** = {'|q / ref - 1|' if problem.error_kind == 'rel' else '|q - ref|'} of q = `{problem.quantity}`; "
             f"**reference: {problem.reference_text}"
             + (f" ({res_text(problem, min(rows, key=lambda x: x['dx'])['res'])} here; that run's error column says "
                "`reference`)" if problem.reference is None and rows else "") + "**.")
    if problem.note:
        L += ["", problem.note]
    L += ["", "CPU time is the run's own (user + system, measured by the study): the machine is shared, so wall "
          "time (also given) is inflated by the load; each run uses one engine thread (OMP_NUM_THREADS=1 unless set), so CPU "
          "time is the wall time on an idle core. p-steps/s = particles x steps / CPU time. corr. = the correction pass's share of "
          "the wall time.", ""]
    cols = problem.columns + sorted(problem.derived)
    head = ["option", "variant", "resolution", "particles", "steps"] + cols + ["error", "CPU [s]", "wall [s]",
                                                                              "p-steps/s", "corr.", "command"]
    L.append("| " + " | ".join(head) + " |")
    L.append("|" + "---|" * len(head))
    for r in rows:
        err = "reference" if r.get("is_reference") else ("no finest run" if r.get("no_reference") else g(r["error"], 3))
        if not r["ok"]:
            err = "failed: " + r["status"].replace("|", "/")
        L.append("| " + " | ".join([r["option_label"], r["variant"] or "-", res_text(problem, r["res"]),
                                    g(r["particles"]), g(r["steps"])]
                                   + [g(r["metrics"].get(c)) for c in cols]
                                   + [err, g(r["cpu_s"], 3), g(r["wall_s"], 3), g(r["psps_cpu"], 3),
                                      pct(r["correction_share"]),
                                      f"`{command_text(problem, r)}`"]) + " |")
    if any(r.get("no_reference") for r in rows):
        L += ["", "no finest run: this option or variant was not run at the finest resolution, so it has no "
              "reference comparable with the others' and no error."]
    L += ["", "## Observed convergence order", "",
          "Slope of log(error) against log(dx) (least squares), and the local orders between successive "
          "resolutions." + (" The reference is the finest run of the same option, which has no error of its "
                            "own here: these orders say how fast the option settles, not that it converges to "
                            "the right answer, and they over-state the order when the finest run is itself far "
                            "from converged (the three-solution order does not)." if problem.reference is None else ""), "",
          "The three-solution order (last column, problems without an analytic value) compares the three "
          "finest runs of an option: p = log(|q1 - q2| / |q2 - q3|) / log(dx1 / dx2), none when the "
          "differences change sign.", "",
          "| option | variant | dx [mm] : error | order | local orders | caveat | three-solution order |",
          "|---|---|---|---|---|---|---|"]
    for c in conv:
        pts = ", ".join(f"{d * 1e3:.3g} : {e:.3g}" for d, e in c["points"]) or "-"
        L.append(f"| {OPTION_LABEL[c['option']]} | {c['variant'] or '-'} | {pts} | {g(c['order'], 3)} | "
                 f"{', '.join(f'{x:.2f}' for x in c['local']) or '-'} | {c['note'] or '-'} | {g(c['p3'], 3)} |")
    if cmp:
        L += ["", "## Each option against AV alone", "",
              "Ratios over the AV-alone run at the same resolution (error ratio < 1: more accurate). "
              "Removed / pass = the fraction of AV's error the option removes (1 - error ratio) over the "
              "fraction of the wall time its correction pass takes: what each per cent of time in the pass buys.", "",
              "| resolution | option | error | AV error | error ratio | CPU ratio | steps ratio | correction pass share | removed / pass |",
              "|---|---|---|---|---|---|---|---|---|"]
        for c in cmp:
            L.append(f"| {res_text(problem, c['res'])} | {OPTION_LABEL[c['option']]} | {g(c['error'], 3)} | "
                     f"{g(c['av_error'], 3)} | {g(c['error_ratio'], 3)} | {g(c['cpu_ratio'], 3)} | "
                     f"{g(c['steps_ratio'], 3)} | "
                     f"{pct(c['correction_share'])} | "
                     f"{g((1 - c['error_ratio']) / c['correction_share'], 3) if finite(c['error_ratio']) and finite(c['correction_share']) and c['correction_share'] > 0 else '-'} |")
    pick = problem.pick_res if problem.pick_res in {r["res"] for r in rows} else (rows[-1]["res"] if rows else None)
    at = [r for r in rows if r["res"] == pick and r["ok"]]
    if at:
        passes = sorted({k for r in at for k in r["passes"]}, key=lambda k: -max(r["passes"].get(k, 0) / r["wall_s"] for r in at))
        L += ["", f"## Where the time goes ({res_text(problem, pick)})", "",
              "Share of each run's wall time per pass (`pass_time_s` of summary.json).", "",
              "| option | variant | wall [s] | " + " | ".join(passes) + " |", "|---|---|---|" + "---|" * len(passes)]
        for r in at:
            L.append(f"| {r['option_label']} | {r['variant'] or '-'} | {g(r['wall_s'], 3)} | "
                     + " | ".join(f"{100 * r['passes'].get(k, 0) / r['wall_s']:.1f} %" if k in r["passes"] else "-"
                                  for k in passes) + " |")
    if peers:
        L += ["", "## Peer rows (PySPH)", "", problem.peer_note, "",
              "CPU scaled = the peer's CPU time x sphlua's simulated time / the peer's (its cost for the same "
              "simulated time, assuming a constant rate); the plot and the matched-accuracy ratios use it.", "",
              f"| run | source | resolution | particles | steps | simulated [s] | {problem.peer_quantity} | error | CPU [s] | "
              "CPU scaled [s] | wall [s] | p-steps/CPU s | status | command |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for p in peers:
            L.append(f"| {p['name']} | {p['source']} | {res_text(problem, p['res'])} | {g(p['particles'])} | "
                     f"{g(p['steps'])} | {g(p.get('t_final'), 3)} | {g(p['quantity'])} | "
                     f"{g(p['error'], 3) if p['error'] is not None else 'n/a (no common reference)'} | "
                     f"{g(p['cpu_s'], 4)} | {g(p['cpu_scaled'], 4)} | {g(p['wall_s'], 4)} | {g(p['psps_cpu'], 3)} | {p['status']} | `{p['command']}` |")
        for mt in matched:
            p = mt["peer"]
            if mt["run"] is None:
                L.append(f"\nNo sphlua run here is as accurate as {p['name']} (error {g(p['error'], 3)}).")
            else:
                r = mt["run"]
                L.append(f"\nMatched accuracy: {p['name']} reaches error {g(p['error'], 3)} in {g(p['cpu_scaled'], 4)} CPU s "
                         f"(scaled to {g(p['t_ours'], 3)} s simulated); "
                         f"the cheapest sphlua run at least as accurate is {r['option_label']}"
                         f"{' (' + r['variant'] + ')' if r['variant'] else ''} at {res_text(problem, r['res'])}: "
                         f"error {g(r['error'], 3)} in {g(r['cpu_s'], 3)} CPU s, **{mt['ratio']:.0f} x less CPU time**.")
            if mt["same"]:
                sm = mt["same"]
                L.append(f"Same resolution, AV alone (PySPH's dissipation): sphlua error {g(sm['error'], 3)} in "
                         f"{g(sm['cpu_s'], 3)} CPU s against the peer's {g(p['error'], 3)} in {g(p['cpu_scaled'], 4)} s "
                         f"(x {mt['same_ratio']:.1f} CPU).")
    elif problem.peers:
        L += ["", "## Peer rows (PySPH)", "", "None in this study run (`--no-peer`, or no peer summary available)."]
    L.append("")
    with open(path, "w") as f:
        f.write("\n".join(L))
