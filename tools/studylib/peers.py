"""Peer (PySPH) rows: run tools/pysph/run_peer.py for a problem's peer entries
(cached like sphlua's runs), or read summary.json files an earlier run left,
or fall back to the figures measured in tools/pysph/README.md (transcribed in
peers_measured.json, each with its command), saying which."""
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RUN_PEER = os.path.join(ROOT, "tools", "pysph", "run_peer.py")
PYTHON = "/usr/bin/python3"


def have_pysph():
    try:
        r = subprocess.run([PYTHON, "-c", "import pysph"], capture_output=True)
    except OSError:
        return False
    return r.returncode == 0


def measured():
    with open(os.path.join(HERE, "peers_measured.json")) as f:
        return json.load(f)


def peer_row(problem, peer, summary, source):
    m = summary.get("metrics", {})
    q = m.get(problem.peer_quantity) if problem.peer_quantity else None
    return {"name": peer.name, "res": peer.res, "source": source, "quantity": q,
            "wall_s": summary.get("wall_time_s"), "cpu_s": summary.get("cpu_time_s"),
            "steps": summary.get("steps"), "particles": summary.get("particles"),
            "status": summary.get("status"), "command": summary.get("command", ""),
            "metrics": m, "load_average": summary.get("load_average"),
            "t_final": summary.get("t_final") or summary.get("parameters", {}).get("tf")}


def rows(problem, out, mode, quick, log):
    """mode: 'run' (run missing peer runs), 'read' (existing summaries, else the
    measured table), 'none'."""
    if mode == "none" or not problem.peers:
        return []
    table = measured().get(problem.key, {})
    result = []
    available = None
    for peer in problem.peers:
        if quick and not peer.quick:
            continue
        d = os.path.join(out, problem.key, "peer", peer.name)
        summary_path = os.path.join(d, "summary.json")
        if mode == "run" and not os.path.exists(summary_path):
            if available is None:
                available = have_pysph()
                if not available:
                    log(f"{problem.key}: PySPH is not installed ({PYTHON} -c 'import pysph' fails): "
                        "no peer run, measured figures used where transcribed")
            if available:
                cmd = [PYTHON, RUN_PEER, peer.problem, "--out", d, *peer.args]
                log("  peer: " + " ".join(cmd))
                subprocess.run(cmd, stdout=subprocess.DEVNULL)
        if os.path.exists(summary_path):
            with open(summary_path) as f:
                result.append(peer_row(problem, peer, json.load(f), "run by this study"))
        elif peer.name in table:
            result.append(peer_row(problem, peer, table[peer.name], "tools/pysph/README.md (measured, transcribed)"))
    return result
