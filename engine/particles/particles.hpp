// Particle storage: structure of arrays. Fields that only some effects need
// (strength, viscosity, correction) are allocated only when the scene enables
// them; `allocated()` lists what exists, so tests can check that a disabled
// effect brings no field.
#pragma once
#include <string>
#include <vector>

#include "core/types.hpp"

namespace sphlua {

struct FieldSet {
  bool strength = false;    // S, L, eps_p
  bool viscosity = false;   // a_av, de_av
  bool correction = false;  // smoothed AV fields
  bool artificial_stress = false;  // R
  bool xsph = false;        // v_xsph
  bool av_switch = false;   // alpha_av
  bool friction = false;    // friction_power (walls with Coulomb friction)
  bool plane_stress = false;  // thickness (2-D plane stress)
  bool work_velocity = false;  // v_work: leapfrog with AV (the work pass recomputes the old AV)
};

template <int D>
struct Particles {
  using Vec = typename Dim<D>::Vec;
  using Mat = typename Dim<D>::Mat;

  // always present
  std::vector<Vec> x, v, a;
  std::vector<Real> m, rho, e, h, c, p, drho;
  // Energy rate in three parts (see integrators/leapfrog.hpp): the pressure
  // and AV work that mirrors the old acceleration a^n, the one that mirrors
  // the new acceleration a^{n+1}, and everything else (the correction).
  std::vector<Real> de_old, de_new, de;
  std::vector<Real> rho0;          // reference density of the particle's material
  std::vector<int> body, material;
  std::vector<unsigned char> fixed;
  // Stable particle id: the index in the order the scene built the particles
  // (bodies in order, each body's lattice order). Storage order changes when
  // the particles are reordered along a space-filling curve
  // (particles/reorder.hpp); id follows each particle, so output and decks
  // can follow particles across steps. Ghost rows hold their source's id.
  std::vector<int> id;
  // strength
  std::vector<Mat3> S;             // deviatoric stress
  std::vector<Mat> L;              // velocity gradient dv^a/dx^b
  std::vector<Real> eps_p;         // equivalent plastic strain
  // viscosity
  std::vector<Vec> a_av;
  std::vector<Real> de_av;
  std::vector<Real> mu_max;        // max_j |mu_ij|, for the AV time-step limit
  std::vector<Real> alpha_av;      // per-particle AV alpha (Morris-Monaghan switch)
  std::vector<Vec> v_work;         // the velocity the last momentum pass saw (leapfrog + AV: work_pass.hpp)
  // correction
  std::vector<Vec> a_av_smooth;
  std::vector<Real> de_av_smooth;

  // artificial stress
  std::vector<Mat> R;
  // XSPH
  std::vector<Vec> v_xsph;         // XSPH velocity correction: dx/dt = v + v_xsph
  // wall friction
  std::vector<Real> friction_power;  // kinetic energy turned into heat by wall friction [W]
  // plane stress
  std::vector<Real> thickness;     // t / t0, from the out-of-plane strain rate

  FieldSet fields;

 private:
  // f resized to n entries, new ones `zero`. Growing past the capacity
  // reserves n plus 1/32, not the doubling std::vector::resize does: the
  // first mirror-ghost set would otherwise double every field's memory
  // (measured: 0.4 kB per particle on the 3-D bar), and the slack keeps a
  // slowly growing ghost set from reallocating at every rebuild.
  template <class T>
  static void grow(std::vector<T>& f, std::size_t n, const T& zero) {
    if (n > f.capacity()) f.reserve(n + n / 32 + 16);
    f.resize(n, zero);
  }
  // The one list of fields and the effects that own them; new entries are zero.
  void resize_all(std::size_t n) {
    for (auto* f : {&x, &v, &a}) grow(*f, n, Vec::Zero().eval());
    for (auto* f : {&m, &rho, &e, &h, &c, &p, &drho, &de_old, &de_new, &de, &rho0}) grow(*f, n, 0.0);
    grow(body, n, 0); grow(material, n, 0); grow(fixed, n, static_cast<unsigned char>(0)); grow(id, n, -1);
    if (fields.strength) { grow(S, n, Mat3::Zero().eval()); grow(L, n, Mat::Zero().eval()); grow(eps_p, n, 0.0); }
    if (fields.viscosity) { grow(a_av, n, Vec::Zero().eval()); grow(de_av, n, 0.0); grow(mu_max, n, 0.0); }
    if (fields.correction) { grow(a_av_smooth, n, Vec::Zero().eval()); grow(de_av_smooth, n, 0.0); }
    if (fields.artificial_stress) grow(R, n, Mat::Zero().eval());
    if (fields.xsph) grow(v_xsph, n, Vec::Zero().eval());
    if (fields.av_switch) grow(alpha_av, n, 0.0);
    if (fields.work_velocity) grow(v_work, n, Vec::Zero().eval());
    if (fields.friction) grow(friction_power, n, 0.0);
    if (fields.plane_stress) grow(thickness, n, 1.0);
  }

 public:

  // Particles [0, owned) are the simulated ones; [owned, size()) are ghost
  // copies (mirror images at walls and symmetry planes, later halo copies
  // from other ranks): pair passes read them as neighbours, nothing
  // integrates them, and reductions and output never see them.
  std::size_t owned = 0;

  std::size_t size() const { return x.size(); }
  std::size_t ghosts() const { return size() - owned; }

  // Resizes every allocated field to owned + g entries (capacity is kept,
  // so a steady ghost count allocates nothing per step).
  void resize_ghosts(std::size_t g) { resize_all(owned + g); }

  void allocate(std::size_t n, FieldSet f) {
    fields = f;
    owned = n;
    resize_all(n);
  }

  std::vector<std::string> allocated() const {
    std::vector<std::string> out{"x", "v", "a", "m", "rho", "e", "h", "c", "p", "drho", "de_old", "de_new", "de",
                                 "rho0", "body", "material", "fixed", "id"};
    if (fields.strength) out.insert(out.end(), {"S", "L", "eps_p"});
    if (fields.viscosity) out.insert(out.end(), {"a_av", "de_av", "mu_max"});
    if (fields.correction) out.insert(out.end(), {"a_av_smooth", "de_av_smooth"});
    if (fields.artificial_stress) out.push_back("R");
    if (fields.xsph) out.push_back("v_xsph");
    if (fields.av_switch) out.push_back("alpha_av");
    if (fields.friction) out.push_back("friction_power");
    if (fields.plane_stress) out.push_back("thickness");
    if (fields.work_velocity) out.push_back("v_work");
    return out;
  }
};

}  // namespace sphlua
