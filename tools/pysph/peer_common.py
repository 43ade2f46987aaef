"""Shared pieces of the PySPH peer wrappers (plate.py, rings.py, taylor2d.py, hvi.py).

Each wrapper subclasses one of PySPH's shipped example Applications and mixes in
`Probe`, which
  * records scalar diagnostics every --probe-every steps into DIR/history.csv
    (PySPH's own HDF5 dumps are too sparse for a tip trace or a KE history, and
    cost far more to write),
  * stops the run at the first non-finite value (NaN/Inf) instead of letting it
    run on with garbage,
  * times only the solve (not PySPH's one-off Cython compile in setup) and writes
    DIR/run.json with the timing, the step count and every input parameter.
run_peer.py reads history.csv, run.json and the HDF5 dumps to compute metrics.
"""
import csv
import json
import math
import os
import sys
import time

import numpy as np

import pysph
from compyle.config import get_config  # PySPH's --openmp lands here, not in options


def kinetic_energy(*arrays):
    """Kinetic energy per unit depth (2-D: m is mass per unit depth)."""
    return float(sum(0.5 * np.sum(a.m * (a.u ** 2 + a.v ** 2 + a.w ** 2)) for a in arrays))


class Probe:
    """Mixin for a PySPH Application; put it first in the bases."""

    probe_every = 10  # default, the wrapper may change it
    example = "?"     # the shipped PySPH example the wrapper builds on

    # -- hooks for the wrapper ----------------------------------------
    def peer_options(self, group):
        """Add wrapper-specific command-line options."""

    def peer_consume(self, options):
        """Apply wrapper-specific options (called before particles are made)."""

    def probe(self):
        """Return a dict of scalar diagnostics of the current state."""
        return {}

    def peer_parameters(self):
        """Return a dict of the physical and numerical inputs of the run."""
        return {}

    # -- PySPH Application overrides ------------------------------------
    def add_user_options(self, group):
        group.add_argument("--probe-every", type=int, default=None,
                           help="record diagnostics every N steps")
        self.peer_options(group)

    def consume_user_options(self):
        if self.options.probe_every:
            self.probe_every = self.options.probe_every
        self.peer_consume(self.options)

    def post_step(self, solver):
        # PySPH calls post_step after the integrator step but *before* it
        # advances solver.t and solver.count, hence the +dt and +1.
        n = solver.count + 1
        if n % self.probe_every == 0:
            self._record(solver, solver.t + solver.dt, n)

    # -- internals ------------------------------------------------------
    def _record(self, solver, t, step):
        row = {"t": t, "step": step, "dt": solver.dt}
        row.update(self.probe())
        if self._csv is None:
            self._csv = csv.DictWriter(self._csv_file, fieldnames=list(row))
            self._csv.writeheader()
        # Streamed and flushed, and run.json refreshed every minute, so that a
        # run stopped from outside (time limit, kill) still has a usable record.
        self._csv.writerow(row)
        self._csv_file.flush()
        self._last_step, self._last_t = step, t
        if not all(math.isfinite(v) for v in row.values()):
            self._stop_reason = "non-finite value at step %d" % step
            solver.set_max_steps(0)  # the solver loop ends at its next check
        if time.perf_counter() - self._last_json > 60:
            self._write_run(solver, "running")

    def _write_run(self, solver, stop_reason):
        self._last_json = time.perf_counter()
        counts = {pa.name: int(pa.get_number_of_particles()) for pa in self.particles}
        omp = bool(get_config().use_openmp)
        run = {
            "peer": "pysph %s" % pysph.__version__,
            "example": self.example,
            "command": " ".join([sys.executable] + sys.argv),
            "wall_time_s": time.perf_counter() - self._w0,  # solve only, no Cython build
            "cpu_time_s": time.process_time() - self._c0,   # all threads of this process
            "steps": int(solver.count),
            "t_final": max(float(solver.t), self._last_t),  # solver.t is 0 after a crash
            "stop_reason": stop_reason,
            "particles": sum(counts.values()),
            "particles_by_array": counts,
            "load_average": [self._load0, os.getloadavg()[0]],  # 1-min, at start and now
            "openmp": omp,
            "threads": int(os.environ.get("OMP_NUM_THREADS", "0")) if omp else 1,
            "parameters": dict(
                dt=self._dt0,
                tf=float(solver.tf),
                kernel=type(solver.kernel).__name__,
                integrator=type(solver.integrator).__name__,
                **self.peer_parameters()),
        }
        tmp = os.path.join(self.output_dir, "run.json.tmp")
        with open(tmp, "w") as f:
            json.dump(run, f, indent=2)
        os.replace(tmp, os.path.join(self.output_dir, "run.json"))

    def peer_main(self):
        self._stop_reason, self._csv = None, None
        self.setup()
        solver = self.solver
        self._dt0 = float(solver.dt)  # the last step may be shortened to land on tf
        self._load0 = os.getloadavg()[0]  # the machine may be shared: say how busy it was
        self._csv_file = open(os.path.join(self.output_dir, "history.csv"), "w", newline="")
        self._w0, self._c0, self._last_json = time.perf_counter(), time.process_time(), 0.0
        self._record(solver, solver.t, 0)
        try:
            self.solve()
        except Exception as e:  # e.g. NNPS giving up when a particle flies off
            self._stop_reason = "crashed at step %d: %s" % (solver.count, e)
        if self._stop_reason is None and self._last_step != solver.count:
            self._record(solver, solver.t, solver.count)  # the last, unless it crashed
        self._csv_file.close()
        if self._stop_reason is None:
            done = abs(solver.t - solver.tf) <= 1e-9 * solver.tf
            self._stop_reason = "tf reached" if done else "max steps reached"
        self._write_run(solver, self._stop_reason)
