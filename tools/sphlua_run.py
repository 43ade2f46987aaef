"""What the tools share: running sphlua on a deck and reading what it wrote.

Every tool that runs a deck goes through here, so none of them parses
sphlua's messages or an outside timer's report:
  deck_params(exe, deck)   the parameters the deck declares (sphlua --list-params)
  run_deck(...)            runs a deck, returns its summary.json as a dict
  read_summary(out_dir)    summary.json of a run directory (None if absent)
  read_series(csv, name)   one series of a <name>_series.csv file, as (t, values)
  series_file(out_dir)     the series CSV of a run directory
summary.json carries the run's own cpu_s and max_rss_mb (docs/running.md).
"""
import csv
import glob
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_EXE = os.path.join(ROOT, "build", "sphlua")


class RunFailed(RuntimeError):
    """sphlua exited non-zero; .returncode, .output (its stdout and stderr) and
    .summary (summary.json of the failed run, if it wrote one)."""

    def __init__(self, cmd, returncode, output, summary):
        tail = "\n".join(output.strip().splitlines()[-15:])
        super().__init__(f"{' '.join(cmd)} exited {returncode}:\n{tail}")
        self.returncode, self.output, self.summary = returncode, output, summary


def _paths(exe, deck):
    """The executable absolute, the deck relative to the project root when it
    lies inside it (runs start there, so summaries name decks/...)."""
    if not os.path.isabs(deck) and not os.path.exists(deck) and os.path.exists(os.path.join(ROOT, deck)):
        deck = os.path.join(ROOT, deck)  # "decks/x.lua" named from the root
    deck = os.path.abspath(deck)
    inside = os.path.commonpath([deck, ROOT]) == ROOT
    return os.path.abspath(exe), os.path.relpath(deck, ROOT) if inside else deck


def deck_params(exe, deck):
    """{name: {"type": ..., "default": ...}} of the deck's sph.params; nothing else of the deck runs."""
    exe, deck = _paths(exe, deck)
    r = subprocess.run([exe, deck, "--list-params"], capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        raise RuntimeError(f"cannot read the parameters of {deck}:\n{r.stdout}{r.stderr}")
    return json.loads(r.stdout)["parameters"]


def value_text(v):
    """A parameter value as name=value takes it (floats exactly)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, float) else str(v)


def command(exe, deck, params=None, out=None, extra=()):
    cmd = [exe, deck, *(f"{k}={value_text(v)}" for k, v in sorted((params or {}).items())), *extra]
    return cmd + (["--out", out] if out else [])


def read_summary(out_dir):
    try:
        with open(os.path.join(out_dir, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def run_deck(exe, deck, params=None, out=None, extra=(), env=None, prefix=(), check=True):
    """Runs `exe deck name=value... extra... --out out` from the project root
    (so summaries name decks relative to it) and returns the summary. With
    check=False a failed run returns its summary (status != "ok") instead of
    raising RunFailed."""
    exe, deck = _paths(exe, deck)
    if out:
        out = os.path.abspath(out)
    cmd = [*prefix, *command(exe, deck, params, out, extra)]
    if out:
        os.makedirs(out, exist_ok=True)
        stale = os.path.join(out, "summary.json")
        if os.path.exists(stale):
            os.remove(stale)
    run_env = dict(os.environ)
    run_env.update(env or {})
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=run_env)
    summary = read_summary(out) if out else None
    if r.returncode != 0 and (check or summary is None):
        raise RunFailed(cmd, r.returncode, r.stdout + r.stderr, summary)
    return summary


def series_file(out_dir):
    got = glob.glob(os.path.join(out_dir, "*_series.csv"))
    return got[0] if got else None


def read_series(path, name):
    t, v = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["series"] == name:
                t.append(float(row["t"]))
                v.append(float(row["value"]))
    return t, v


def resolution_study(exe, deck, out, variants, ns, metrics, extra=(), jobs=2):
    """Runs `deck n=N <variant params> snapshots=1` for every (label, params)
    of `variants` and every N of `ns` under out/runs/ (a run whose
    summary.json exists is not run again), and returns one row per run:
    variant, n, ok, command, the `metrics`, steps, wall_s, and `order`, the
    observed convergence order of l1_rho_rel from the previous resolution."""
    import math
    import time
    from concurrent.futures import ThreadPoolExecutor

    def one(job):
        label, params, n = job
        args = [f"n={n}", *params, *extra]
        name = "_".join(a.replace("=", "-") for a in args)
        d = os.path.join(out, "runs", name)
        if read_summary(d) is None:
            t0 = time.time()
            run_deck(exe, deck, out=d, extra=[*args, "snapshots=1"], check=False)
            print(f"  {name}: {time.time() - t0:.1f} s", flush=True)
        s = read_summary(d) or {"error": "no summary"}
        row = {"variant": label, "n": n, "ok": s.get("status") == "ok",
               "command": f"sphlua {os.path.relpath(os.path.join(ROOT, deck), ROOT)} " + " ".join(args)}
        if row["ok"]:
            row.update({k: s["metrics"][k] for k in metrics})
            row["steps"], row["wall_s"] = s["steps"], s["wall_time_s"]
        else:
            row["error"] = s.get("error", "failed")
        return row

    os.makedirs(out, exist_ok=True)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        rows = list(pool.map(one, [(label, params, n) for label, params in variants for n in ns]))
    for label, _ in variants:
        mine = [r for r in rows if r["variant"] == label and r["ok"]]
        for lo, hi in zip(mine, mine[1:]):
            hi["order"] = math.log(lo["l1_rho_rel"] / hi["l1_rho_rel"]) / math.log(hi["n"] / lo["n"])
    return rows


def resolution_table(argv, doc, deck, out_default, n_default, variants, metrics, title, preamble, columns):
    """The command line and the output of a tool that runs `deck` over
    resolution and variants (resolution_study): OUT/runs.csv with every
    row, OUT/table.md with `title`, a line saying which tool made it when,
    `preamble` (what the problem is, what each column means), and one table
    row per run from `columns`, (heading, row -> text) pairs after the
    variant and n (a failed run's row says why), then every run's command."""
    import argparse
    import sys
    import time
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "sphlua"))
    ap.add_argument("--out", default=os.path.join(ROOT, out_default))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--n", default=n_default)
    a, extra = ap.parse_known_args(argv)
    a.exe, a.out = os.path.abspath(a.exe), os.path.abspath(a.out)  # the runs start in ROOT
    ns = [int(x) for x in a.n.split(",")]
    rows = resolution_study(a.exe, deck, a.out, variants, ns, metrics, extra, a.jobs)
    fields = ["variant", "n", "ok", *metrics, "order", "steps", "wall_s", "command"]
    with open(os.path.join(a.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    tool = os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)
    made = (f"Made by `{tool}` on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}"
            + (f" (extra: {' '.join(extra)})" if extra else "") + ". ")
    L = [f"# {title}", "", made + preamble, "",
         "| variant | n | " + " | ".join(h for h, _ in columns) + " |",
         "|---|---|" + "---|" * len(columns)]
    for r in rows:
        if r["ok"]:
            cells = [cell(r) for _, cell in columns]
        else:
            cells = [f"failed: {r['error'][:80]}"] + [""] * (len(columns) - 1)
        L.append(f"| {r['variant']} | {r['n']} | " + " | ".join(cells) + " |")
    L += ["", "Commands:", ""] + [f"    {r['command']}" for r in rows]
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print(f"wrote {a.out}/table.md and runs.csv")
    return 0


def order_text(row):
    """The observed order of a resolution_study row, or '-' for the coarsest."""
    return f"{row['order']:.2f}" if "order" in row else "-"
