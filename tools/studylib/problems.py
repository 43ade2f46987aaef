"""The study's problems, one declarative entry each.

A problem names its deck, the resolution parameter and its grid (full and
--quick), the fixed parameters, the quantity compared and its reference
(analytic, or None: the finest run of the same option), the metric columns of
its table and the peer (PySPH) rows. Dissipation options and extra axes
(integrator, kernel, ...) are shared below; an option or axis whose parameter
the deck does not declare is skipped for that deck, and a problem whose deck
is missing is skipped, so a new deck or a new deck parameter is one entry."""
from dataclasses import dataclass, field
from typing import Callable, Optional

# Dissipation options: key, label, the deck parameters they set. The keys are
# used in file names and in Axis.options.
OPTIONS = [
    ("noav", "AV off", {"av": "false", "correction": "off"}),
    ("av", "AV", {"av": "true", "correction": "off"}),
    ("sr", "AV + correction (paper), no limiter", {"av": "true", "correction": "shaw-reid", "form": "paper", "limiter": "none"}),
    ("shepard", "AV + correction, Shepard, no limiter", {"av": "true", "correction": "shaw-reid", "form": "shepard", "limiter": "none"}),
    ("cons", "AV + correction, conservative, no limiter", {"av": "true", "correction": "shaw-reid", "form": "conservative",
                                               "limiter": "none"}),
    ("mm97", "AV, Morris-Monaghan switch", {"av": "true", "correction": "off", "switch": "morris-monaghan"}),
    ("balsara", "AV, Balsara switch", {"av": "true", "correction": "off", "switch": "balsara"}),
    ("shock", "AV, shock switch", {"av": "true", "correction": "off", "switch": "shock"}),
    ("srl", "AV + limited correction (paper)", {"av": "true", "correction": "shaw-reid", "form": "paper",
                                                "limiter": "shock"}),
    ("consl", "AV + limited correction, conservative", {"av": "true", "correction": "shaw-reid",
                                                        "form": "conservative", "limiter": "shock"}),
]
OPTION_LABEL = {k: label for k, label, _ in OPTIONS}
# Parameters an option may leave unset in a deck that lacks them (AV off does
# not need a correction switch); every other parameter of the option must exist.
OPTIONAL_PARAMS = {"correction", "limiter"}
# Parameters decks gained after runs were cached, with the value that gives
# what those runs did (the correction had no shock limiter: limiter = "none",
# bitwise the same results). A cached summary without the parameter counts as
# made with this value, and the value is left out of the run's directory name,
# so those runs stay valid; the command line passes it, since the deck's
# default may be another.
SINCE_ADDED = {"limiter": "none"}


@dataclass
class Axis:
    """An extra axis: param takes each of values beyond the first (the first is
    the deck's default, i.e. the base runs) for the listed options at the listed
    resolutions (None: all)."""
    param: str
    values: list
    options: Optional[list] = None
    res: Optional[list] = None
    quick: bool = False       # also in --quick runs


@dataclass
class Peer:
    """A PySPH run: how to run it (run_peer.py arguments) and the sphlua
    resolution it matches; metrics are read from its summary.json."""
    name: str
    problem: str              # run_peer.py problem name
    args: list
    res: object               # matching value of the deck's resolution parameter
    quick: bool = False


@dataclass
class Problem:
    key: str
    deck: str
    title: str
    res_param: str
    full: list
    quick: list
    dx: Callable              # (resolution value, params) -> dx [m]
    quantity: str             # metric compared with the reference
    reference: object = None  # float, "metric:NAME" (from the deck), or None (finest run)
    reference_text: str = ""
    error_kind: str = "rel"   # "rel": |q / ref - 1|, "abs": |q - ref|
    fixed: dict = field(default_factory=dict)
    quick_fixed: dict = field(default_factory=dict)
    columns: list = field(default_factory=list)
    derived: dict = field(default_factory=dict)   # name -> f(metrics, params)
    options: list = field(default_factory=lambda: [k for k, _, _ in OPTIONS])
    axes: list = field(default_factory=list)
    quick_options: Optional[list] = None          # --quick: only these options
    option_res: dict = field(default_factory=dict)  # option -> full-grid resolutions it runs at (default all)
    axis_res: dict = field(default_factory=dict)    # axis parameter -> resolutions it runs at (overrides the axis's)
    history: Optional[tuple] = None               # (series, y label, normalise by first value)
    history_res: object = None                    # resolution of the history plot (default finest)
    pick_res: object = None                       # "the resolution a user would pick"
    peers: list = field(default_factory=list)
    peer_quantity: Optional[str] = None           # the peer's metric for `quantity`
    peer_note: str = ""
    note: str = ""


# Axes every problem gets when its deck declares the parameter.
COMMON_AXES = [
    # the predictor-corrector costs two force evaluations a step: in --quick only where cheap (P1)
    Axis("integrator", ["leapfrog", "predictor-corrector"], options=["av", "sr"], quick=False),
]

# The benchmarks' option sets (the switches added for the wall rebound are
# not run on them: their tables and cached runs stay as they were).
BENCHMARK_OPTIONS = ["noav", "av", "sr", "shepard", "cons", "mm97"]
# The wall rebound's: the options before the correction had a limiter.
DROP_OPTIONS = ["noav", "av", "sr", "shepard", "cons", "mm97", "balsara", "shock"]
# The shock problems (exact solutions): every option, the correction with and
# without its shock limiter (docs/formulation.md 6).
SHOCK_OPTIONS = ["av", "shock", "mm97", "balsara", "sr", "cons", "srl", "consl"]

# The wall rebound (decks/drop.lua) in each dimension: every option.
def _drop(dim, full, quick, title, reference_text):
    return Problem(
        key=f"W{dim}", deck="drop.lua", title=title,
        res_param="n", full=full, quick=quick,
        dx=lambda n, p: 0.01 / float(n),
        quantity="ke_recovery", reference=1.0, reference_text=reference_text,
        fixed={"dim": str(dim), "snapshots": "1"},
        columns=["ke_recovery", "ke_total_recovery", "rebound_velocity_err", "contact_time_err",
                 "energy_drift_max", "min_internal_energy_J", "min_specific_internal_energy"],
        history=("ke", "kinetic energy / initial", True), pick_res=10, options=list(DROP_OPTIONS),
        note="ke_recovery: the rigid-body kinetic energy after the release over the impact's (the restitution "
             "squared); ke_total_recovery: all kinetic energy, mean over the free flight; contact_time_err "
             "against 2 L / c0 (rod) or Hertz (disc, sphere). docs/contact.md reads this table.",
    )


PROBLEMS = [
    Problem(
        key="P1", deck="rods.lua", title="P1 elastic rods (1-D)",
        res_param="n", full=[50, 100, 200, 400], quick=[50, 100],
        dx=lambda n, p: 0.1 / float(n),
        quantity="ke_recovery", reference=1.0,
        reference_text="analytic: all kinetic energy comes back (1-D wave theory, ke_recovery = 1)",
        fixed={"snapshots": "1"},
        columns=["ke_recovery", "contact_time_err", "rebound_velocity_err", "peak_stress_err", "energy_drift_max"],
        history=("ke", "kinetic energy / initial", True), history_res=200, pick_res=200,
        options=BENCHMARK_OPTIONS + ["srl", "consl"],
        note="Other errors against the exact solution are columns (contact_time_err, rebound_velocity_err, "
             "peak_stress_err); energy_drift_max is the total-energy drift (0 for an energy-conserving scheme).",
    ),
    Problem(
        key="P2", deck="plate.lua", title="P2 oscillating plate (2-D)",
        res_param="dx", full=[0.004, 0.002, 0.001], quick=[0.005],  # quick: PySPH's quick dx
        dx=lambda v, p: float(v),
        quantity="period_s", reference="metric:period_exact_s",
        reference_text="analytic: thin-plate period T = 0.2541 s",
        fixed={"periods": "1.2", "snapshots": "1"},
        columns=["period_s", "period_err", "amplitude_first_m", "periods_measured"],
        derived={"amplitude_err": lambda m, p: (m["amplitude_first_m"] / 0.1154 - 1)
                 if "amplitude_first_m" in m else None},
        axes=[Axis("kernel", ["cubic-spline", "wendland-c2"], options=["av", "sr"], res=[0.004])],
        quick_options=["av", "sr"],
        option_res={k: [0.004, 0.002] for k in ("noav", "sr", "shepard", "cons")},  # 1 mm: ~10 CPU min a run
        axis_res={"integrator": [0.004, 0.002]},
        history=("tip_y", "tip displacement [m]", False), history_res=0.002, pick_res=0.002,
        peers=[Peer("pysph_dx4mm", "plate", ["--dx", "0.004", "--dt", "2e-5"], 0.004),
               Peer("pysph_dx2mm", "plate", [], 0.002)],
        peer_quantity="period",
        peer_note="PySPH: EPEC integrator, dt = 2e-5 s (dx = 4 mm) and 1e-5 s (2 mm) fixed, 1.0 s simulated "
                  "(about 3.5 periods) against sphlua's 1.2 periods; its period is the mean of its three cycles (the first "
                  "alone: 0.2891 s at dx = 2 mm, error 0.138, tools/pysph/README.md).",
        note="amplitude_err: first tip amplitude against the first-mode v_tip / omega = 0.1154 m (AV damping "
             "shows here). Runs cover 1.2 periods (the period is the first cycle).",
    ),
    Problem(
        key="P3", deck="rings.lua", title="P3 colliding rubber rings (2-D)",
        res_param="dx", full=[0.002, 0.001], quick=[0.002],
        dx=lambda v, p: float(v),
        quantity="ke_recovery", reference=None,
        reference_text="no analytic value: the finest run of the same option",
        fixed={"snapshots": "1"}, quick_fixed={"t_end": "1e-4"},
        columns=["ke_recovery", "max_detached_particles", "stable", "separated", "separation_time_s"],
        axes=[Axis("artificial_stress", [0.3, 0], options=["av"], quick=True)],
        quick_options=["av", "sr"],
        pick_res=0.001,
        peers=[Peer("pysph_dx2mm", "rings", ["--dx", "0.002", "--dt", "4e-8"], 0.002),
               Peer("pysph_dx1mm", "rings", ["--dx", "0.001", "--dt", "2e-8"], 0.001)],
        peer_quantity="ke_recovery",
        peer_note="PySPH's ke_recovery is KE at separation over KE(0); sphlua's is KE at t_end (4e-4 s) "
                  "over KE(0), after separation, while the rings vibrate: not the same instant.",
        note="stable = no detached particle at any check (every 10 steps). The quick run (t_end = 1e-4 s) ends "
             "before the rings separate.",
    ),
    Problem(
        key="P4", deck="taylor2d.lua", title="P4 Taylor bar, 2-D plane strain",
        res_param="dx", full=[0.000769696, 0.000384848, 0.000192424], quick=[0.00153939, 0.000769696],
        dx=lambda v, p: float(v),
        quantity="final_length", reference=None,
        reference_text="no analytic value: the finest run of the same option",
        fixed={"snapshots": "1"}, quick_fixed={"t_end": "4e-5"},
        columns=["final_length", "final_length_mm", "face_width", "face_width_mm", "ke_fraction_final", "max_eps_p"],
        axes=[Axis("kernel", ["cubic-spline", "wendland-c2"], options=["av", "sr"], res=[0.000384848])],
        option_res={"shepard": [0.000769696, 0.000384848], "noav": [0.000769696, 0.000384848]},
        axis_res={"integrator": [0.000769696, 0.000384848]},
        quick_options=["av", "sr"],
        pick_res=0.000384848,
        peers=[Peer("pysph_dx0.385mm", "taylor2d", ["--dt", "5e-9", "--tf", "1e-4"], 0.000384848)],
        peer_quantity="length_at_ke_min",
        peer_note="PySPH's bar rebounds instead of coming to rest; its row is the state at its KE minimum "
                  "(48.5 us), WendlandQuintic h = 2 dx, PEC, AV alpha = beta = 0.5, XSPH 0.5.",
        note="sphlua's face_width is the width of the first two particle rows; PySPH's is the whole bar's.",
    ),
    Problem(
        key="P5", deck="taylor3d.lua", title="P5 Taylor bar, 3-D copper",
        res_param="dx", full=[0.0016, 0.0008], quick=[0.0016],  # 0.4 mm: 6.5 CPU min a run (docs/validation.md)
        dx=lambda v, p: float(v),
        quantity="final_length_mm", reference=21.4,
        reference_text="literature band: final length 21.4 to 21.5 mm (21.4 used)",
        fixed={"snapshots": "1"},
        columns=["final_length_mm", "footprint_radius_mm"],
        options=["av", "sr", "cons", "mm97"], quick_options=["av", "sr"],
    ),
    Problem(
        key="P6", deck="parkes.lua", title="P6 Parkes cantilever (2-D)",
        res_param="dx", full=[0.002], quick=[0.002],  # 1 mm: about 40 CPU min a run
        dx=lambda v, p: float(v),
        quantity="tip_deflection_mm", reference=16.6,
        reference_text="rigid-perfectly-plastic theory: 16.6 mm (an upper bound; agreement within 30 % expected)",
        fixed={"snapshots": "1"},
        columns=["tip_deflection_mm", "tip_deflection_ratio", "max_deflection_mm", "elastic_amplitude_mm", "hinge_x_mm"],
        options=["noav", "av", "sr", "cons", "mm97"], quick_options=["noav", "av"],
    ),
    Problem(
        key="P7", deck="hvi.lua", title="P7 high-velocity impact (2-D)",
        res_param="dx", full=[0.0008, 0.0004], quick=[0.0004],
        dx=lambda v, p: float(v),
        quantity="energy_drift_max", reference=0.0, error_kind="abs",
        reference_text="total energy is conserved: error = |energy drift|",
        fixed={"snapshots": "1"},
        columns=["stable", "energy_drift_max", "max_speed_ratio", "dt_ratio_min", "penetration_mm", "perforated"],
        options=["av", "sr", "cons", "mm97", "srl", "consl"], quick_options=["av", "sr"],
        peers=[Peer("pysph_quick_stiffened", "hvi", ["--quick", "--", "--as-shipped"], 0.0004)],
        peer_quantity="energy_drift",
        peer_note="PySPH with Mie-Grueneisen blows up after about 190 steps; its row is the shipped "
                  "stiffened-gas input (tools/pysph/README.md).",
    ),
    _drop(1, [10, 20, 40, 80], [10, 20], "W1 elastic rod dropped on a wall (1-D)",
          "analytic: the rod leaves at v0 with all its kinetic energy (1-D wave theory)"),
    _drop(2, [10, 20, 40], [10], "W2 elastic disc dropped on a wall (2-D)",
          "quasi-static Hertz: all kinetic energy comes back"),
    _drop(3, [6, 10], [6], "W3 elastic sphere dropped on a wall (3-D)",
          "quasi-static Hertz: all kinetic energy comes back"),
]
PROBLEMS += [
    Problem(
        key="S1", deck="sod.lua", title="S1 Sod's shock tube (1-D gas)",
        res_param="n", full=[200, 400, 800], quick=[200],
        dx=lambda n, p: 1.0 / float(n),
        quantity="shock_position_err", reference=0.0, error_kind="abs",
        reference_text="exact Riemann solution: error = |shock position error| / domain length",
        fixed={"snapshots": "1"},
        columns=["l1_rho_rel", "shock_position_err", "l1_u", "l1_p"],
        options=list(SHOCK_OPTIONS), pick_res=400,
        note="Errors against the exact solution (the deck's Riemann solver, checked against tools/exact): "
             "l1_rho_rel = L1 density error over the left state, shock_position_err over the domain length. "
             "Where the correction must not be used without its limiter: compare sr, cons with srl, consl.",
    ),
    Problem(
        key="S2", deck="noh.lua", title="S2 Noh's planar shock (1-D gas, variable h)",
        res_param="n", full=[100, 200, 400], quick=[100],
        dx=lambda n, p: 1.0 / float(n),
        quantity="rho_post", reference="metric:rho_post_exact",
        reference_text="exact: post-shock density rho0 (gamma + 1) / (gamma - 1)",
        fixed={"snapshots": "1"},
        columns=["rho_post_err", "shock_position_err", "l1_rho_rel", "l1_u", "l1_p"],
        options=list(SHOCK_OPTIONS), pick_res=200,
        note="rho_post: mean density over 0.3 to 0.8 of the exact shock position; shock_position_err "
             "relative to the exact position. A run that fails (the unlimited correction) is a row with "
             "its error message.",
    ),
]
for _p in PROBLEMS:
    if not _p.key[0] in "WS" and _p.options == [k for k, _, _ in OPTIONS]:
        _p.options = list(BENCHMARK_OPTIONS)
