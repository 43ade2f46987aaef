"""OUT/README.md (an index of every table and plot) and OUT/summary.md (per
problem: the headline figures computed from the runs, then the advice
paragraph, hand-written in advice.md after reading those figures)."""
import os
import re
import time

from .problems import OPTION_LABEL, OPTIONS
from .report import finite, g, res_text

HERE = os.path.dirname(os.path.abspath(__file__))


def write_index(out, results, skipped, args, pysph, peer_mode):
    L = ["# Accuracy against cost: the study", "",
         f"Made by `tools/study.py{' --quick' if args.quick else ''}` on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}. "
         "Advice and headline figures: [summary.md](summary.md); every option at the resolution a user would "
         "pick, across problems: [options.md](options.md).", ""]
    if peer_mode == "none":
        L.append("Peer rows: left out (`--no-peer`).")
    elif pysph is False:
        L.append("Peer rows: PySPH is not installed here (`/usr/bin/python3 -c 'import pysph'` fails); "
                 "the rows are the figures measured earlier (tools/pysph/README.md).")
    else:
        L.append("Peer rows: PySPH runs made by this study where present, otherwise the figures measured "
                 "in [tools/pysph/README.md](../../tools/pysph/README.md), each row says which.")
    L += ["", "| problem | table | runs (CSV) | error vs CPU time | history | runs | failed |", "|---|---|---|---|---|---|---|"]
    for r in results:
        p = r["problem"]
        hist = f"[history.png]({p.key}/history.png)" if r["history"] else "-"
        L.append(f"| {p.title} | [table.md]({p.key}/table.md) | [runs.csv]({p.key}/runs.csv) | "
                 f"[pareto.png]({p.key}/pareto.png) | {hist} | {len(r['rows'])} | {sum(not x['ok'] for x in r['rows'])} |")
    for p, why in skipped:
        L.append(f"| {p.title} | skipped: {why} | | | | | |")
    L.append("")
    for r in results:
        p = r["problem"]
        L += [f"## {p.title}", "", f"![error against CPU time]({p.key}/pareto.png)", ""]
        if r["history"]:
            L += [f"![history]({p.key}/history.png)", ""]
    with open(os.path.join(out, "README.md"), "w") as f:
        f.write("\n".join(L))


def advice():
    """The hand-written paragraphs, by problem key."""
    path = os.path.join(HERE, "advice.md")
    if not os.path.exists(path):
        return {}
    text = open(path).read()
    parts = re.split(r"^## (P\d+)\s*$", text, flags=re.M)
    return {parts[i]: parts[i + 1].strip() for i in range(1, len(parts) - 1, 2)}


def facts(r):
    """Headline lines computed from the runs."""
    p, rows = r["problem"], r["rows"]
    out = []
    ress = sorted({x["res"] for x in rows}, key=lambda v: -p.dx(v, {}))
    pick = p.pick_res if p.pick_res in ress else ress[-1]
    at = [x for x in rows if x["res"] == pick and x["ok"]]
    ranked = sorted([x for x in at if finite(x["error"])], key=lambda x: x["error"])
    if ranked:
        out.append(f"At {res_text(p, pick)} (error = {p.quantity} against the {p.reference_text.split(':')[0]} "
                   "value), best first: " + "; ".join(
                       f"{x['option_label']}{' [' + x['variant'] + ']' if x['variant'] else ''} "
                       f"{g(x['error'], 3)} in {g(x['cpu_s'], 3)} s" for x in ranked) + ".")
    for c in r["cmp"]:
        if c["res"] == pick and c["option"] == "sr":
            out.append(f"Correction (paper) against AV alone at {res_text(p, pick)}: error x {g(c['error_ratio'], 3)}, "
                       f"CPU time x {g(c['cpu_ratio'], 3)}, the correction pass is {100 * (c['correction_share'] or 0):.1f} % "
                       "of the wall time.")
    for c in r["conv"]:
        if c["option"] in ("av", "sr") and not c["variant"] and c["order"] is not None:
            out.append(f"Observed order, {OPTION_LABEL[c['option']]}: {c['order']:.2f}"
                       + (f" ({c['note']})" if c["note"] else "")
                       + (f"; from the three finest solutions: {c['p3']:.2f}" if c["p3"] is not None else "") + ".")
    for m in r["matched"]:
        if m["run"] is not None:
            out.append(f"PySPH {m['peer']['name']}: error {g(m['peer']['error'], 3)} in {g(m['peer']['cpu_scaled'], 4)} CPU s "
                       "(scaled to the same simulated time); "
                       f"sphlua {m['run']['option_label']} at {res_text(p, m['run']['res'])} is at least as accurate "
                       f"({g(m['run']['error'], 3)}) in {g(m['run']['cpu_s'], 3)} s: {m['ratio']:.0f} x less CPU.")
        if m["same"] is not None:
            sm = m["same"]
            out.append(f"PySPH {m['peer']['name']} against sphlua AV alone at the same resolution: "
                       f"{p.quantity} {g(m['peer']['quantity'])} against {g(sm['quantity'])}, error "
                       f"{g(m['peer']['error'], 3)} against {g(sm['error'], 3)}, "
                       f"CPU {g(m['peer']['cpu_scaled'], 4)} s (scaled) against {g(sm['cpu_s'], 3)} s "
                       f"(x {m['same_ratio']:.1f}).")
    failed = [x for x in rows if not x["ok"]]
    if failed:
        out.append("Failed runs: " + "; ".join(f"{x['option_label']} {res_text(p, x['res'])} ({x['status']})"
                                               for x in failed) + ".")
    return out


def write_summary(out, results, quick):
    adv = advice()
    L = ["# Accuracy against cost: summary", "",
         "Per problem: figures computed by `tools/study.py` from the runs (regenerated on every run), then "
         "the advice paragraph. **The advice paragraphs are written by hand** (tools/studylib/advice.md) after "
         "reading the figures of the full study; a `--quick` study shows them too, but its figures are the "
         "coarse ones." if not quick else
         "Per problem: figures computed by `tools/study.py --quick` (coarse and short runs: not the figures "
         "the advice was written from).", ""]
    for r in results:
        p = r["problem"]
        L += [f"## {p.title}", "", f"Table: [{p.key}/table.md]({p.key}/table.md).", ""]
        L += [f"- {x}" for x in facts(r)]
        if not quick and p.key in adv:
            L += ["", "**Advice (hand-written from the figures above):** " + adv[p.key]]
        L.append("")
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(L))


def write_options(out, results):
    """One table across problems: each option's error and CPU time at the
    resolution a user would pick (the problem's pick_res), base variants."""
    cols = []
    for r in results:
        p = r["problem"]
        ress = {x["res"] for x in r["rows"]}
        pick = p.pick_res if p.pick_res in ress else max(r["rows"], key=lambda x: -x["dx"])["res"]
        cols.append((p, pick, {x["option"]: x for x in r["rows"] if x["res"] == pick and not x["variant"]}))
    L = ["| option | " + " | ".join(f"{p.key}, {res_text(p, pick)}: error (value), CPU" for p, pick, _ in cols) + " |",
         "|---|" + "---|" * len(cols)]
    for key, label, _ in OPTIONS:
        cells = []
        for p, pick, by in cols:
            x = by.get(key)
            if x is None:
                cells.append("-")
            elif not x["ok"]:
                cells.append("fails")
            else:
                e = "ref." if x.get("is_reference") else g(x["error"], 2)
                cells.append(f"{e} ({g(x['quantity'], 3)}), {g(x['cpu_s'], 2)} s")
        if any(c != "-" for c in cells):
            L.append(f"| {label} | " + " | ".join(cells) + " |")
    L += ["", "Error: " + "; ".join(f"{p.key} `{p.quantity}` against {p.reference_text.split(':')[0]}"
                                   for p, _, _ in cols) + "; the value in brackets. ref.: the "
          "finest run of the option is at this resolution (no error of its own)."]
    with open(os.path.join(out, "options.md"), "w") as f:
        f.write("\n".join(L) + "\n")
