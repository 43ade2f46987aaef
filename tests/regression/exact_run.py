"""What the checks of the exact-solution decks share (check_sod.py,
check_noh.py, check_sedov.py): the run's summary, its last snapshot at the
deck's final time, bounded checks that print PASS/FAIL, and the comparison
of a deck's own L1 errors and shock position with tools/exact/measure.py's."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from exact import measure  # noqa: E402


class Run:
    def __init__(self, out, deck):
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        self.metrics, self.params = s["metrics"], s["parameters"]
        self.h5 = os.path.join(out, f"{deck}.h5")
        self.failed = []

    def check(self, name, value, bound):
        ok = abs(value) <= bound
        print(f"{'PASS' if ok else 'FAIL'} {name}: {value:.3e} (bound {bound:.1e})")
        if not ok:
            self.failed.append(name)

    def last_snapshot(self):
        snap = measure.read_snapshot(self.h5, -1)
        self.check("last snapshot is at the deck's final time", snap["time"] - self.metrics["t"], 1e-15)
        return snap

    def same_as_measure(self, sol, **region):
        """The deck's l1_rho, l1_u, l1_p and shock position against measure()'s
        from the same particles (the same definition: to round-off)."""
        m = self.metrics
        got = measure.measure(self.last_snapshot(), sol, **region)
        for q in ("rho", "u", "p"):
            self.check(f"deck's l1_{q} against measure()", m[f"l1_{q}"] / got[f"l1_{q}"] - 1, 1e-10)
        self.check("deck's shock position against measure()", m["shock_position"] - got["shock_position"], 1e-12)
        return got

    def finish(self, shown):
        print(json.dumps({k: self.metrics[k] for k in shown}, indent=1))
        if self.failed:
            print(f"{len(self.failed)} checks failed")
            return 1
        return 0
