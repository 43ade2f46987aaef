"""Plans the runs of a problem and runs the missing ones.

A run is a set of deck parameters; its directory name is made of them, and a
run is skipped when its directory holds a summary.json with the same
parameters (and study_run.json, the CPU time the study measured), so a study
re-run after a change only runs what is missing."""
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

from sphlua_run import deck_params, value_text

from .problems import OPTIONS, OPTIONAL_PARAMS, COMMON_AXES, SINCE_ADDED


@dataclass
class Run:
    problem: str
    option: str                  # option key
    variant: dict                # axis parameters that differ from the base run
    res: object                  # value of the resolution parameter
    params: dict                 # every parameter passed on the command line
    dir: str
    summary: dict = None
    cpu_s: float = None
    returncode: int = None
    cached: bool = False

    @property
    def variant_text(self):
        return ", ".join(f"{k}={v}" for k, v in sorted(self.variant.items()))


fmt_value = value_text


def run_name(params):
    """The directory name: every parameter but those at their SINCE_ADDED value."""
    return "_".join(f"{k}-{params[k]}" for k in sorted(params) if SINCE_ADDED.get(k) != params[k])


def plan(problem, exe, deck_path, out, quick, log):
    """Every run of the problem's grid that the deck supports."""
    known = deck_params(exe, deck_path)
    if problem.res_param not in known:
        log(f"{problem.key}: {problem.deck} has no parameter '{problem.res_param}': skipped")
        return []
    resolutions = problem.quick if quick else problem.full
    fixed = dict(problem.fixed)
    if quick:
        fixed.update(problem.quick_fixed)
    fixed = {k: v for k, v in fixed.items() if k in known}
    option_keys = problem.quick_options if (quick and problem.quick_options) else problem.options
    options = []
    for key, _, params in OPTIONS:
        if key not in option_keys:
            continue
        missing = [p for p in params if p not in known and p not in OPTIONAL_PARAMS]
        if missing:
            log(f"{problem.key}: option '{key}' skipped: {problem.deck} has no parameter {', '.join(missing)}")
            continue
        options.append((key, {k: v for k, v in params.items() if k in known}))
    axes = []
    for ax in COMMON_AXES + problem.axes:
        if ax.param not in known:
            continue
        if quick and not ax.quick:
            continue
        axes.append(ax)
    runs = []
    for res in resolutions:
        for key, oparams in options:
            allowed = None if quick else problem.option_res.get(key)  # a thinning of the full grid
            if allowed is not None and res not in allowed:
                continue
            variants = [{}]
            for ax in axes:
                if ax.options is not None and key not in ax.options:
                    continue
                ax_res = problem.axis_res.get(ax.param, ax.res)
                if ax_res is not None and res not in ax_res:
                    continue
                variants += [{ax.param: fmt_value(v)} for v in ax.values[1:]]
            for var in variants:
                params = {**fixed, **oparams, **var, problem.res_param: fmt_value(res)}
                d = os.path.join(out, problem.key, "runs", run_name({problem.res_param: params[problem.res_param],
                                                                    **oparams, **var}))
                runs.append(Run(problem.key, key, var, res, params, d))
    return runs


def same_params(summary, params):
    got = summary.get("parameters", {})
    for k, v in params.items():
        if k not in got and SINCE_ADDED.get(k) == v:
            continue  # run before the deck had the parameter, with what this value does
        if k not in got:
            return False
        g = got[k]
        if isinstance(g, bool):
            if str(g).lower() != v.lower():
                return False
        elif isinstance(g, (int, float)):
            try:
                if abs(float(g) - float(v)) > 1e-12 * max(1.0, abs(float(g))):
                    return False
            except ValueError:
                return False
        elif str(g) != v:
            return False
    return True


def load_cached(run):
    try:
        with open(os.path.join(run.dir, "summary.json")) as f:
            s = json.load(f)
        with open(os.path.join(run.dir, "study_run.json")) as f:
            meta = json.load(f)
    except (OSError, ValueError):
        return False
    if not same_params(s, run.params) or s.get("status") == "running":  # "running": a run that was killed
        return False
    run.summary, run.cpu_s, run.returncode, run.cached = s, meta.get("cpu_s"), meta.get("returncode"), True
    return True


def command(exe, deck_path, run):
    return [exe, deck_path, *(f"{k}={v}" for k, v in sorted(run.params.items())), "--out", run.dir]


def execute(exe, deck_path, run, log):
    os.makedirs(run.dir, exist_ok=True)
    for stale in ("summary.json", "study_run.json"):
        if os.path.exists(os.path.join(run.dir, stale)):
            os.remove(os.path.join(run.dir, stale))
    cmd = command(exe, deck_path, run)
    t0 = time.time()
    with open(os.path.join(run.dir, "stdout.txt"), "w") as so:
        # one engine thread per run (unless the caller sets OMP_NUM_THREADS):
        # the study's cost figure is CPU time, which threads spinning at their
        # barriers inflate (measured 4x with --jobs 2 on two cores)
        env = dict(os.environ)
        env.setdefault("OMP_NUM_THREADS", "1")
        env.setdefault("OMP_WAIT_POLICY", "passive")
        proc = subprocess.Popen(cmd, stdout=so, stderr=subprocess.STDOUT, env=env)
        # wait4 gives this child's own CPU time: wall times on a shared machine
        # are inflated by the load, CPU time much less so
        _, status, ru = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    run.returncode = proc.returncode
    run.cpu_s = ru.ru_utime + ru.ru_stime
    with open(os.path.join(run.dir, "study_run.json"), "w") as f:
        json.dump({"cpu_s": run.cpu_s, "returncode": run.returncode, "elapsed_s": time.time() - t0,
                   "command": " ".join(cmd)}, f, indent=1)
    try:
        with open(os.path.join(run.dir, "summary.json")) as f:
            run.summary = json.load(f)
    except (OSError, ValueError):
        run.summary = None
    state = "ok" if run.returncode == 0 else f"exit {run.returncode}"
    log(f"  ran {os.path.basename(run.dir)}: {state}, {run.cpu_s:.1f} s CPU")


def run_all(exe, deck_path, runs, jobs, force, log):
    todo = [r for r in runs if force or not load_cached(r)]
    log(f"  {len(runs) - len(todo)} cached, {len(todo)} to run")
    if jobs <= 1:
        for r in todo:
            execute(exe, deck_path, r, log)
    else:
        with ThreadPoolExecutor(jobs) as pool:
            list(pool.map(lambda r: execute(exe, deck_path, r, log), todo))
