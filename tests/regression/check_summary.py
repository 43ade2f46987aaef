#!/usr/bin/env python3
"""Asserts conditions on metrics of one or more summary.json files.

  check_summary.py A=out/a/summary.json [B=...] 'A.ke_recovery >= 0.95' ...

Each condition is a Python expression over NAME.metric (metrics first, then
run statistics such as NAME.steps). Prints every value it used, exits 1 on the
first condition that fails."""
import json
import sys
from types import SimpleNamespace


def load(path):
    with open(path) as f:
        s = json.load(f)
    flat = dict(s)
    flat.update(s.get("metrics", {}))
    return SimpleNamespace(**{k: v for k, v in flat.items() if isinstance(v, (int, float, str))})


def main(argv):
    env, conds = {}, []
    for a in argv:
        if "=" in a and a.split("=", 1)[0].isidentifier() and a.endswith(".json"):
            name, path = a.split("=", 1)
            env[name] = load(path)
        else:
            conds.append(a)
    ok = True
    for c in conds:
        value = eval(c, {"abs": abs, "min": min, "max": max}, env)
        print(("PASS " if value else "FAIL ") + c)
        ok = ok and bool(value)
    for name, s in env.items():
        print(name, {k: v for k, v in vars(s).items() if not isinstance(v, str)})
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
