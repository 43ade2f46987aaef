// 2-D conservation checks with strength: two elastic-plastic steel discs in an
// off-centre head-on impact (linear momentum; energy with AV off), the
// Shaw-Reid correction's exact momentum bookkeeping, and a rotating disc
// (angular momentum).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"

using namespace sphlua;

namespace {

constexpr double kR = 5e-3, kDx = 0.5e-3, kV = 200.0, kRho0 = 7850.0;

struct DiscsOptions {
  bool av = true;
  bool correction = false;
  StrengthKind strength = StrengthKind::VonMises;
  EosKind eos = EosKind::Linear;
  long steps = 200;
};

MaterialSpec steel(StrengthKind strength, EosKind eos) {
  MaterialSpec m;
  m.name = "steel";
  m.rho0 = kRho0;
  m.eos.kind = eos;
  m.eos.K = 160e9;
  m.eos.C = 3630.0;
  m.eos.S = 1.8;
  m.eos.Gamma = 1.81;
  m.strength.kind = strength;
  m.strength.mu = 80e9;
  m.strength.yield = 0.6e9;
  return m;
}

SceneSpec base_scene(const DiscsOptions& o) {
  SceneSpec s;
  s.dim = 2;
  s.hdx = 1.3;
  s.cfl = 0.3;
  s.max_steps = o.steps;
  s.viscosity.enabled = o.av;
  s.viscosity.alpha = 1.0;
  s.viscosity.beta = 1.0;
  s.correction.kind = o.correction ? CorrectionKind::ShawReid : CorrectionKind::Off;
  s.contact = ContactMode::CompressionOnly;
  s.materials.push_back(steel(o.strength, o.eos));
  return s;
}

// Two discs of radius 5 mm, +-200 m/s along x, centres 3 mm apart in y, so
// close along the line of centres that the first particles touch at once.
// The right disc's lattice is shifted by a fraction of dx: the scene has no
// point symmetry, so total momentum is not conserved "by symmetry" (a
// point-symmetric scene would hide a force that is not antisymmetric per
// pair). The two discs then hold different particle counts and the initial
// momentum is not exactly zero; what is checked is that it does not change.
SceneSpec discs_scene(const DiscsOptions& o) {
  SceneSpec s = base_scene(o);
  const double dy = 3e-3;
  const double dxc = std::sqrt((2 * kR + kDx) * (2 * kR + kDx) - dy * dy);
  const Vec3 ca{-0.5 * dxc, -0.5 * dy, 0}, cb{0.5 * dxc, 0.5 * dy, 0};
  BodySpec a;
  a.name = "left";
  a.dx = kDx;
  a.x = lattice_fill(*make_disc(ca, kR), 2, kDx);
  a.v.assign(a.x.size(), Vec3{kV, 0, 0});
  BodySpec b;
  b.name = "right";
  b.dx = kDx;
  b.x = lattice_fill(*make_disc(cb, kR), 2, kDx, Vec3{cb[0] - kR + 0.31 * kDx, cb[1] - kR + 0.17 * kDx, 0});
  b.v.assign(b.x.size(), Vec3{-kV, 0, 0});
  s.bodies = {a, b};
  return s;
}

struct DiscsResult {
  double m_total = 0;
  double max_dp = 0;          // max over steps of |p(t) - p(0)|
  double max_dp_pred = 0;     // same, minus the momentum the correction is predicted to remove
  double max_corr_dp = 0;     // max |predicted correction momentum|
  double max_energy_drift = 0;
  double max_mean_eps_p = 0;  // plasticity actually happens
  double min_sigma_xx = 0;    // and the impact is real
  long steps = 0;
  long particles = 0;
  long left = 0, right = 0;
};

DiscsResult run_discs(const DiscsOptions& o) {
  auto sim = Simulation::create(discs_scene(o));
  DiscsResult r;
  Vec3 p0{0, 0, 0};
  double e0 = 0, t_prev = 0, lambda = 1.0;
  bool first = true;
  double Aprev[2] = {0, 0};
  double pred[2] = {0, 0};  // correction momentum accumulated by the leapfrog kicks
  const bool corr = o.correction && o.av;
  sim->add_hook(1, [&](StepView& s) {
    const Vec3 p = s.momentum();
    // sum_i m_i <a_av>_i, the only part of sum_i m_i a_i that the pair sums
    // do not cancel exactly
    double A[2] = {0, 0};
    if (corr) {
      const auto m = s.values("m"), ax = s.values("a_av_smooth_x"), ay = s.values("a_av_smooth_y");
      for (std::size_t i = 0; i < m.size(); ++i) { A[0] += m[i] * ax[i]; A[1] += m[i] * ay[i]; }
    }
    if (first) {
      first = false;
      p0 = p;
      e0 = s.total_energy();
      r.m_total = s.reduce("m", Reduce::Sum);
      r.particles = s.particle_count();
      r.left = s.particle_count(0);
      r.right = s.particle_count(1);
    } else {
      // kick-drift-kick: v^{n+1} = v^n + dt/2 (a^n + a^{n+1}), a = ... - lambda <a_av>
      const double dt = s.time() - t_prev;
      for (int d = 0; d < 2; ++d) pred[d] -= lambda * 0.5 * dt * (Aprev[d] + A[d]);
    }
    double dp = 0, dpp = 0, cp = 0;
    for (int d = 0; d < 2; ++d) {
      dp = std::max(dp, std::abs(p[d] - p0[d]));
      dpp = std::max(dpp, std::abs(p[d] - p0[d] - pred[d]));
      cp = std::max(cp, std::abs(pred[d]));
    }
    r.max_dp = std::max(r.max_dp, dp);
    r.max_dp_pred = std::max(r.max_dp_pred, dpp);
    r.max_corr_dp = std::max(r.max_corr_dp, cp);
    r.max_energy_drift = std::max(r.max_energy_drift, std::abs(s.total_energy() - e0) / e0);
    if (o.strength == StrengthKind::VonMises)
      r.max_mean_eps_p = std::max(r.max_mean_eps_p, s.reduce("eps_p", Reduce::Mean));
    r.min_sigma_xx = std::min(r.min_sigma_xx, s.reduce("sigma_xx", Reduce::Min));
    Aprev[0] = A[0];
    Aprev[1] = A[1];
    t_prev = s.time();
    r.steps = s.step();
  });
  sim->run();
  return r;
}

}  // namespace

TEST_CASE("2-D discs: linear momentum is conserved to round-off (AV on, plastic)", "[momentum2d][conservation]") {
  for (EosKind eos : {EosKind::Linear, EosKind::MieGruneisen}) {
    DiscsOptions o;
    o.eos = eos;
    const auto r = run_discs(o);
    const double scale = r.m_total * kV;
    INFO((eos == EosKind::Linear ? "linear" : "Mie-Grueneisen") << " EOS: " << r.particles << " particles ("
         << r.left << " + " << r.right << "), " << r.steps << " steps, max |p - p0| / (M v0) = " << r.max_dp / scale
         << ", mean eps_p " << r.max_mean_eps_p << ", min sigma_xx " << r.min_sigma_xx);
    CHECK(r.steps == 200);
    CHECK(r.left != r.right);          // the scene really is asymmetric
    CHECK(r.max_mean_eps_p > 1e-4);    // the impact is plastic ...
    CHECK(r.min_sigma_xx < -1e9);      // ... and strong
    CHECK(r.max_dp / scale < 1e-12);
  }
}

TEST_CASE("2-D discs: with the Shaw-Reid correction, momentum changes exactly by -lambda sum m <a_av>",
          "[momentum2d][conservation][correction]") {
  // The paper's correction is not conservative (formulation.md 6: sum_i m_i
  // <a_av>_i is not exactly zero). What must hold to round-off is that it is
  // the only source: p(t) - p(0) = -lambda sum_steps dt/2 (A^n + A^{n+1}),
  // A = sum_i m_i <a_av>_i from the a_av_smooth fields.
  DiscsOptions o;
  o.correction = true;
  const auto r = run_discs(o);
  const double scale = r.m_total * kV;
  INFO(r.steps << " steps: max |p - p0| / (M v0) = " << r.max_dp / scale << ", predicted correction momentum "
       << r.max_corr_dp / scale << ", max |p - p0 - predicted| / (M v0) = " << r.max_dp_pred / scale);
  CHECK(r.steps == 200);
  CHECK(r.max_dp_pred / scale < 1e-12);
  CHECK(r.max_corr_dp / scale > 1e-10);  // the bookkeeping is tested on a non-trivial amount
}

TEST_CASE("2-D discs: total energy drift < 1e-3 with AV off (elastic)", "[momentum2d][conservation]") {
  DiscsOptions o;
  o.av = false;
  o.strength = StrengthKind::Elastic;
  const auto r = run_discs(o);
  INFO(r.steps << " steps: max relative energy drift " << r.max_energy_drift << ", max |p - p0| / (M v0) "
       << r.max_dp / (r.m_total * kV) << ", min sigma_xx " << r.min_sigma_xx);
  CHECK(r.steps == 200);
  CHECK(r.min_sigma_xx < -1e9);
  CHECK(r.max_energy_drift < 1e-3);
  CHECK(r.max_dp / (r.m_total * kV) < 1e-12);
}

namespace {

struct SpinResult {
  double max_rel_dLz = 0, Lz0 = 0, max_s = 0;
  long steps = 0;
};

SpinResult run_spin(double omega, bool av, StrengthKind strength) {
  DiscsOptions o;
  o.av = av;
  o.strength = strength;
  SceneSpec s = base_scene(o);
  BodySpec b;
  b.name = "disc";
  b.dx = kDx;
  b.x = lattice_fill(*make_disc(Vec3{0.7e-3, -0.4e-3, 0}, kR), 2, kDx);
  for (const auto& x : b.x) b.v.push_back(Vec3{-omega * (x[1] + 0.4e-3), omega * (x[0] - 0.7e-3), 0});
  s.bodies = {b};
  auto sim = Simulation::create(s);
  SpinResult r;
  bool first = true;
  sim->add_hook(1, [&](StepView& v) {
    const auto x = v.values("x"), y = v.values("y"), vx = v.values("vx"), vy = v.values("vy"), m = v.values("m");
    double Lz = 0;  // about the origin, not the disc centre: checks the whole torque, not only about the centroid
    for (std::size_t i = 0; i < m.size(); ++i) Lz += m[i] * (x[i] * vy[i] - y[i] * vx[i]);
    if (first) { first = false; r.Lz0 = Lz; }
    r.max_rel_dLz = std::max(r.max_rel_dLz, std::abs(Lz - r.Lz0) / std::abs(r.Lz0));
    if (strength != StrengthKind::None) r.max_s = std::max(r.max_s, v.reduce("von_mises", Reduce::Max));
    r.steps = v.step();
  });
  sim->run();
  return r;
}

}  // namespace

TEST_CASE("2-D rotating disc: angular momentum conserved (elastic, AV off)", "[momentum2d][conservation]") {
  const double omega = 2000.0;  // rad/s: rim speed 10 m/s
  const auto el = run_spin(omega, false, StrengthKind::Elastic);
  const auto hy = run_spin(omega, false, StrengthKind::None);
  INFO("elastic: max |dLz|/Lz " << el.max_rel_dLz << " (max von Mises " << el.max_s << ")");
  INFO("no strength: max |dLz|/Lz " << hy.max_rel_dLz);
  CHECK(el.steps == 200);
  CHECK(el.max_rel_dLz < 1e-6);
  CHECK(hy.max_rel_dLz < 1e-12);
}
