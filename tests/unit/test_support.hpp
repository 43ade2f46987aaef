// What several engine tests share: a self-removing temporary directory,
// a file read whole, the steel the 2-D tests use, and the uniaxially
// strained block whose stress has a closed form, and the colliding blocks
// that carry every kind of state (checkpoint and reorder tests).
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"

namespace sphlua::test {

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag = "test") {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           ("sphlua_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// The snapshots a run wrote to `from`, copied to `to`: a restart into
// `to` continues them (a restart refuses output whose snapshots are missing).
inline void copy_snapshots(const std::filesystem::path& from, const std::filesystem::path& to, const std::string& name) {
  std::filesystem::copy(from / (name + "_snapshots"), to / (name + "_snapshots"),
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Steel, linear EOS (K = 160 GPa), mu = 80 GPa; von Mises with `yield` by default.
inline MaterialSpec steel(double yield = 0.3e9, const std::string& kind = "von-mises") {
  MaterialSpec m;
  m.name = "steel";
  m.rho0 = 7850;
  m.eos = EosSpec::of("linear", {{"K", 160e9}});
  m.strength = kind == "von-mises" ? StrengthSpec::of(kind, {{"mu", 80e9}, {"yield", yield}})
                                   : StrengthSpec::of(kind, {{"mu", 80e9}});
  return m;
}

// An elastic material with a linear EOS: bulk modulus K, shear modulus mu.
inline MaterialSpec elastic(const std::string& name, double rho0, double K, double mu) {
  MaterialSpec m;
  m.name = name;
  m.rho0 = rho0;
  m.eos = EosSpec::of("linear", {{"K", K}});
  m.strength = StrengthSpec::of("elastic", {{"mu", mu}});
  return m;
}

// A 40 mm square block (dx = 1 mm, hdx 1.3, fixed dt 1e-8, AV off) in the
// linear velocity field v = (a x + b y, c x + d y).
inline SceneSpec velocity_block(const MaterialSpec& m, double a, double b, double c, double d, long steps) {
  SceneSpec s;
  s.dim = 2;
  s.hdx = 1.3;
  s.dt = 1e-8;
  s.max_steps = steps;
  s.viscosity.enabled = false;
  s.materials.push_back(m);
  BodySpec bd;
  bd.name = "block";
  bd.dx = 1e-3;
  bd.x = lattice_fill(*make_rectangle({-0.02, -0.02, 0}, {0.02, 0.02, 0}), 2, bd.dx);
  for (const auto& x : bd.x) bd.v.push_back({a * x[0] + b * x[1], c * x[0] + d * x[1], 0});
  s.bodies.push_back(bd);
  return s;
}

// The block strained by v_x = -k x, k = 100/s: L = diag(-k, 0, 0)
// everywhere, so an interior particle has S_xx = -4 mu k t / 3,
// S_yy = S_zz = 2 mu k t / 3 while elastic.
inline SceneSpec straining_block(const MaterialSpec& m, long steps = 20) {
  return velocity_block(m, -100.0, 0, 0, 0, steps);
}

// Two 2-D blocks colliding next to a wall with every effect that brings
// state of its own: strength (S, L, eps_p), AV with the Morris-Monaghan
// switch (alpha_av, Pi_ij), the conservative correction, artificial stress,
// XSPH, compression-only contact (per-pair activity, contact states) and a
// mirror plane (ghost particles and their sources). The checkpoint and the
// reorder tests run it: whatever they carry across a restart or a
// permutation, this scene has.
inline SceneSpec colliding_blocks(IntegratorKind integrator = IntegratorKind::Leapfrog) {
  SceneSpec s;
  s.dim = 2;
  s.dt = 2e-8;
  s.max_steps = 1000;
  s.integrator = integrator;
  s.viscosity.av_switch = AvSwitch::MorrisMonaghan;
  s.correction.kind = CorrectionKind::ShawReid;
  s.correction.form = CorrectionForm::Conservative;
  s.artificial_stress.enabled = true;
  s.xsph.enabled = true;
  s.materials.push_back(steel(0.3e9));
  const double dx = 0.5e-3;
  for (int k = 0; k < 2; ++k) {
    BodySpec b;
    b.name = k == 0 ? "lower" : "upper";
    b.dx = dx;
    const double y0 = k == 0 ? 0.25e-3 : 4.25e-3;
    b.x = lattice_fill(*make_rectangle({-2e-3, y0, 0}, {2e-3, y0 + 4e-3, 0}), 2, dx);
    b.v.assign(b.x.size(), {k == 0 ? 0.0 : 30.0, k == 0 ? 0.0 : -300.0, 0});
    s.bodies.push_back(b);
  }
  s.planes.push_back({"floor", {0, 0, 0}, {0, 1, 0}, PlaneKind::FreeSlip});
  return s;
}

// The particle nearest the origin (of body 0), as a one-particle selection.
inline Selection centre_particle(StepView& st) {
  const auto x = st.values("x"), y = st.values("y");
  long c = 0;
  for (long i = 0; i < static_cast<long>(x.size()); ++i)
    if (x[i] * x[i] + y[i] * y[i] < x[c] * x[c] + y[c] * y[c]) c = i;
  return Selection{0, c, 1};
}

}  // namespace sphlua::test
