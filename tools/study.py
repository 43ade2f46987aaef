#!/usr/bin/python3
"""Accuracy against cost: runs each benchmark problem over resolution x
dissipation option (x integrator, kernel, ... where the deck has them),
compares with the reference and with the peer (PySPH), and writes tables,
plots and a summary.

  tools/study.py [--quick] [--problems P1,P2,...] [--build build] [--out results/study]
                 [--jobs 1] [--force] [--cached] [--peer read|run|none] [--no-peer]

Per problem: OUT/<P>/{runs.csv, table.md, pareto.png[, history.png]} and the
runs in OUT/<P>/runs/ (a run whose summary.json matches its parameters is not
run again; --force reruns; --cached runs nothing and writes the tables and the
index from the runs already there). OUT/README.md indexes everything; OUT/summary.md
gives the headline figures and the advice per problem.
Problems are declared in tools/studylib/problems.py; one whose deck is missing
is skipped. Peers: 'read' (default) uses peer summaries already in OUT/<P>/peer/
or the figures measured in tools/pysph/README.md; 'run' runs the missing peer
runs with tools/pysph/run_peer.py (minutes to an hour each); 'none' (--no-peer)
leaves them out. Run it under nice: it keeps one core busy."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from studylib import peers as peerlib  # noqa: E402
from studylib import plots, report, runner, summary  # noqa: E402
from studylib.problems import PROBLEMS  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="coarsest resolutions, short runs (CI)")
    ap.add_argument("--problems", default="", help="comma-separated keys, e.g. P1,P2 (default: all)")
    ap.add_argument("--build", default="build", help="build directory holding sphlua")
    ap.add_argument("--out", default=None, help="output folder (default results/study, or results/study_quick)")
    ap.add_argument("--jobs", type=int, default=1, help="runs in parallel (default 1)")
    ap.add_argument("--force", action="store_true", help="rerun runs that are cached")
    ap.add_argument("--cached", action="store_true", help="run nothing: tables and index from the cached runs")
    ap.add_argument("--peer", choices=["read", "run", "none"], default="read")
    ap.add_argument("--no-peer", action="store_true", help="same as --peer none")
    a = ap.parse_args(argv)
    exe = os.path.abspath(os.path.join(a.build, "sphlua"))
    if not os.path.exists(exe):
        ap.error(f"no sphlua in {a.build} (build first, or give --build)")
    out = a.out or os.path.join(ROOT, "results", "study_quick" if a.quick else "study")
    peer_mode = "none" if a.no_peer else a.peer
    known = {p.key for p in PROBLEMS}
    wanted = [x.strip() for x in a.problems.split(",") if x.strip()] or [p.key for p in PROBLEMS]
    bad = [w for w in wanted if w not in known]
    if bad:
        ap.error(f"unknown problem {', '.join(bad)} (known: {', '.join(sorted(known))})")
    os.makedirs(out, exist_ok=True)
    log = lambda s: print(s, flush=True)  # noqa: E731
    results, skipped = [], []
    for problem in PROBLEMS:
        if problem.key not in wanted:
            continue
        deck = os.path.join(ROOT, "decks", problem.deck)
        if not os.path.exists(deck):
            log(f"{problem.key}: decks/{problem.deck} does not exist: skipped")
            skipped.append((problem, f"decks/{problem.deck} does not exist"))
            continue
        log(f"{problem.key}: {problem.title}")
        runs = runner.plan(problem, exe, deck, out, a.quick, log)
        if not runs:
            skipped.append((problem, "the deck lacks the resolution parameter"))
            continue
        if a.cached:
            runs = [r for r in runs if runner.load_cached(r)]
            log(f"  {len(runs)} cached runs (--cached: nothing run)")
            if not runs:
                skipped.append((problem, "no cached runs"))
                continue
        else:
            runner.run_all(exe, deck, runs, a.jobs, a.force, log)
        rows = report.build_rows(problem, runs)
        peer_rows = peerlib.rows(problem, out, peer_mode, a.quick, log)
        report.peer_errors(problem, peer_rows, rows)
        conv = report.convergence(rows)
        cmp = report.correction_vs_av(rows)
        matched = report.matched_accuracy(rows, peer_rows)
        d = os.path.join(out, problem.key)
        report.write_csv(os.path.join(d, "runs.csv"), problem, rows, peer_rows)
        report.write_table(os.path.join(d, "table.md"), problem, rows, conv, peer_rows, matched, cmp, a.quick)
        plots.pareto_plot(os.path.join(d, "pareto.png"), problem, rows, peer_rows)
        has_history = bool(problem.history) and plots.history_plot(os.path.join(d, "history.png"), problem, rows)
        results.append({"problem": problem, "rows": rows, "peers": peer_rows, "conv": conv, "cmp": cmp,
                        "matched": matched, "history": has_history})
        failed = [r for r in rows if not r["ok"]]
        log(f"  wrote {d}/table.md ({len(rows)} runs, {len(failed)} failed, {len(peer_rows)} peer rows)")
    pysph = peerlib.have_pysph() if peer_mode != "none" else None
    summary.write_index(out, results, skipped, a, pysph, peer_mode)
    summary.write_summary(out, results, a.quick)
    summary.write_options(out, results)
    log(f"wrote {out}/README.md and {out}/summary.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
