// The scene: everything a deck (or a test) decides before a run starts.
// Plain data, independent of the compile-time dimension, so that the Lua
// binding and the tests can fill it without templates; Simulation::create
// validates it and picks the Dim<1|2|3> engine.
#pragma once
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "../models/parameters.hpp"  // relative: the installed tree has the same layout

namespace sphlua {

using Vec3 = std::array<double, 3>;

// A material's models by name, with their parameters as the deck gave them
// (models/registry.hpp lists the kinds and their parameters: sphlua
// --list-models, docs/models.md).
struct EosSpec {
  std::string kind = "linear";
  ModelParams params;
  // EosSpec::of("mie-grueneisen", {{"C", 3630}, {"S", 1.8}, {"Gamma", 1.81}})
  static EosSpec of(std::string kind, std::map<std::string, double> numbers = {},
                    std::map<std::string, std::string> words = {}) {
    return {std::move(kind), {std::move(numbers), std::move(words)}};
  }
};

struct StrengthSpec {
  std::string kind = "none";  // "none": a fluid
  ModelParams params;
  bool any() const { return kind != "none"; }
  // StrengthSpec::of("von-mises", {{"mu", 80e9}, {"yield", 0.6e9}})
  static StrengthSpec of(std::string kind, std::map<std::string, double> numbers = {},
                         std::map<std::string, std::string> words = {}) {
    return {std::move(kind), {std::move(numbers), std::move(words)}};
  }
};

struct MaterialSpec {
  std::string name;
  double rho0 = 0.0;
  EosSpec eos;
  StrengthSpec strength;
};

enum class KernelKind { CubicSpline, WendlandC2 };

// Time-dependent AV switch (Morris & Monaghan 1997): each particle carries
// its own alpha_i, driven up by compression and decaying to alpha_min
// elsewhere, over tau = h / (decay c). Balsara (1995): alpha_i = alpha f_i,
// f_i = |div v| / (|div v| + |curl v| + 1e-4 c/h), off in shear and rotation.
// Shock (physics/shock_switch_pass.hpp): alpha_i = alpha xi / (xi + shock_xi),
// xi = max(-div v, 0) h / c, off where the compression is not a shock's
// (slow contacts, elastic waves).
enum class AvSwitch { None, MorrisMonaghan, Balsara, Shock };

struct ViscositySpec {
  bool enabled = true;
  double alpha = 1.0;   // with the switch: alpha_max
  double beta = 1.0;    // with the switch: scaled by alpha_i / alpha_max
  double eta = 0.1;  // eta^2 h^2 regularises mu_ij; docs/formulation.md 5
  AvSwitch av_switch = AvSwitch::None;
  double alpha_min = 0.1;
  double decay = 0.2;
  double shock_xi = 0.05;  // shock switch: the compression number at which alpha is half alpha_max
};

enum class CorrectionKind { Off, ShawReid };

// Paper: the kernel sum of Shaw & Reid (2009). Shepard: normalised by the
// kernel sum of volumes. Conservative: exact momentum and energy bookkeeping.
enum class CorrectionForm { Paper, Shepard, Conservative };

// The correction's shock limiter (physics/correction_limiter_pass.hpp):
// None gives back the smoothed AV everywhere, shocks included (the paper);
// Shock gives back only the AV of pairs away from shocks, weighting each
// pair's AV by (1 - f_i)(1 - f_j), f = xi / (xi + shock_xi), xi = max(-div v, 0) h / c.
enum class CorrectionLimiter { None, Shock };

struct CorrectionSpec {
  CorrectionKind kind = CorrectionKind::Off;
  double lambda = 1.0;
  CorrectionForm form = CorrectionForm::Paper;
  CorrectionLimiter limiter = CorrectionLimiter::Shock;
  double shock_xi = 0.1;  // the compression number at which a pair's AV is half withheld from the correction
};

// How particles of different bodies interact (docs/formulation.md 9).
enum class ContactMode {
  Continuum,        // plain SPH sums across bodies: bodies can stick
  CompressionOnly,  // an inter-body pair acts only while approaching or compressed
};

// Tensile-instability fix (Monaghan 2000; Gray, Monaghan & Swift 2001),
// docs/formulation.md 7. Needs a material with strength.
struct ArtificialStressSpec {
  bool enabled = false;
  double eps = 0.3;
  double n = 4.0;
};

// XSPH position update (Monaghan 1989), docs/formulation.md 8.
struct XsphSpec {
  bool enabled = false;
  double eps = 0.5;
};

// A rigid plane bounding the domain, modelled by mirror ghost particles
// (docs/contact.md): `normal` points into the material. The three kinds
// differ in what the plane does when a body pulls away from it:
enum class PlaneKind {
  Wall,      // a rigid wall: pushes, never pulls. Compression-only contact per body, as between
             // bodies (boundaries/wall_contact.hpp): it lets a receding body go
  Bonded,    // a rigid wall the body is bonded to: the mirror always acts, tension included
  Symmetry,  // a symmetry plane: the body's mirror image is its other half (free-slip only)
};
// The images' tangential velocity: mirrored (free-slip: a frictionless
// wall, a symmetry plane) or reversed (no-slip: the wall holds the material).
enum class PlaneSlip { Free, NoSlip };

struct PlaneSpec {
  std::string name;
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 0, 0};
  PlaneKind kind = PlaneKind::Wall;
  PlaneSlip slip = PlaneSlip::Free;
  // Coulomb friction coefficient of a free-slip wall (boundaries/wall_friction.hpp):
  // the tangential force on each particle is at most friction x the normal
  // force the wall exerts on it. 0: frictionless (no friction pass at all).
  double friction = 0.0;
};

// Mass and smoothing length come from the lattice (geometry/lattice.hpp):
// m = rho x site_volume, h = hdx x h_spacing. The defaults (0) are the cubic
// lattice's dx^dim and dx.
struct BodySpec {
  std::string name;
  int material = 0;              // index into SceneSpec::materials
  double dx = 0.0;               // lattice (nearest-neighbour) spacing
  std::vector<Vec3> x;           // particle positions (components beyond dim are 0)
  std::vector<Vec3> v;           // initial velocities, same length as x
  bool fixed = false;            // prescribed motion: velocity stays v, not integrated
  // >= 0: x and v hold a sample of the body (its first site), and the body
  // has `count` particles (--dry-run describes a scene without filling it).
  long count = -1;
  double site_volume = 0.0;      // volume per lattice site; 0: dx^dim
  double h_spacing = 0.0;        // spacing h scales with; 0: dx
  bool rotated_lattice = false;  // sites at any distance from a face (the plane check's advice)
  std::vector<double> rho;       // initial density per particle; empty: the material's rho0
  std::vector<double> e;         // initial specific internal energy per particle; empty: 0
};

struct OutputSpec {
  std::string dir;                    // empty: no files at all (tests)
  std::string name = "run";           // file stem: <dir>/<name>.h5, .xdmf, _series.csv
  double snapshot_every = 0.0;        // simulated time between snapshots; 0: first and last only
  std::vector<std::string> fields;    // empty: the default set
  bool progress = false;              // progress line on stderr
};

// Time integration (docs/formulation.md 10). Leapfrog: kick-drift-kick, one force
// evaluation per step. Predictor-corrector: a half-step predictor and a
// midpoint corrector, two evaluations per step (PySPH's EPEC, so that runs
// can be compared like for like).
enum class IntegratorKind { Leapfrog, PredictorCorrector };
// Stability guards beyond NaN/Inf and time-step collapse (README "When
// things go wrong"). A particle outside the domain or faster than max_speed
// stops the run as a numerical failure.
struct GuardSpec {
  bool domain_given = false;  // false: the initial bounding box grown on each side by 100 of its
                              // sizes plus twice the distance the fastest initial particle covers by t_end
  Vec3 domain_min{0, 0, 0}, domain_max{0, 0, 0};
  double max_speed = 0.0;     // 0: 100 x max(largest initial speed, largest initial sound speed)
  double dt_collapse = 1e-6;  // the run stops when dt < dt_collapse x the first dt
  // The run stops when reaching t_end from the current dt would take more
  // steps than this (a runaway sound speed or velocity: K = 1e30 gives dt =
  // 3e-18 s). 1e8 steps is far beyond any run this engine does in a day.
  double max_projected_steps = 1e8;
};

// The out-of-plane state of a 2-D scene: plane strain (eps_zz = 0, S_zz an
// unknown) or plane stress (sigma_zz = 0, eps_zz solved; physics/plane_stress.hpp).
enum class Planar { Strain, Stress };

// How each particle's smoothing length evolves (docs/smoothing.md).
enum class Smoothing { Constant, Variable };

// An optional pass the deck enabled by name (models/registry.hpp PassModel).
struct OptionalPassSpec {
  std::string name;
  ModelParams params;
};

struct SceneSpec {
  int dim = 0;
  Planar planar = Planar::Strain;  // dim 2 only
  IntegratorKind integrator = IntegratorKind::Leapfrog;
  KernelKind kernel = KernelKind::CubicSpline;
  double hdx = 1.3;
  double cfl = 0.3;
  double dt = 0.0;        // > 0: fixed time step instead of CFL
  double t_end = 0.0;
  long max_steps = 0;     // 0: no limit
  std::string max_steps_reason = "max_steps";  // the stop reason it reports ("steps" for --steps)
  Vec3 gravity{0, 0, 0};
  ViscositySpec viscosity;
  CorrectionSpec correction;
  ContactMode contact = ContactMode::CompressionOnly;
  bool volume_continuity = false;  // continuity in the volume form (docs/formulation.md 3)
  // The smoothing length: constant per particle (hdx times its body's
  // spacing for the whole run) or following the density, h^D rho constant
  // per particle (physics/smoothing_length_pass.hpp, docs/smoothing.md).
  Smoothing smoothing = Smoothing::Constant;
  // Kernel-gradient correction of the velocity gradient (Randles & Libersky
  // 1996; physics/gradient_correction_pass.hpp). Needs a material with strength.
  bool gradient_correction = false;
  // Verlet skin as a fraction of the kernel support: pair candidates reach
  // (1 + skin) support h and are rebuilt when a particle has moved skin/2
  // support h_min; 0 rebuilds every step (neighbors/pair_list.hpp).
  double neighbour_skin = 0.2;
  // Reorder the particles along a space-filling curve (particles/reorder.hpp)
  // once at the start and then every reorder_every steps (api/
  // engine_reorder.hpp says why steps); 0: never (storage stays in build
  // order). Results agree with an unreordered run to round-off.
  long reorder_every = 0;
  ArtificialStressSpec artificial_stress;
  XsphSpec xsph;
  std::vector<PlaneSpec> planes;
  std::vector<MaterialSpec> materials;
  std::vector<BodySpec> bodies;
  std::vector<OptionalPassSpec> passes;  // each at the end of its stage, in this order
  OutputSpec output;
  GuardSpec guards;
};

}  // namespace sphlua
