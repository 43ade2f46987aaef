// Every allocated per-particle field with its name, for code that must see
// all of them (checkpoints, the finiteness guard). The list must match
// Particles::allocated(): visit_fields_checked() throws if a field was added
// there but not here, and a unit test runs it for every effect.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "particles/particles.hpp"

namespace sphlua {

// f(name, vector) for each allocated field, in allocated() order. P may be const.
template <class P, class F>
void visit_fields(P& p, F&& f) {
  f("x", p.x); f("v", p.v); f("a", p.a);
  f("m", p.m); f("rho", p.rho); f("e", p.e); f("h", p.h); f("c", p.c); f("p", p.p); f("drho", p.drho);
  f("de_old", p.de_old); f("de_new", p.de_new); f("de", p.de);
  f("rho0", p.rho0); f("body", p.body); f("material", p.material); f("fixed", p.fixed); f("id", p.id);
  if (p.fields.strength) { f("S", p.S); f("L", p.L); f("eps_p", p.eps_p); }
  if (p.fields.viscosity) { f("a_av", p.a_av); f("de_av", p.de_av); f("mu_max", p.mu_max); }
  if (p.fields.correction) { f("a_av_smooth", p.a_av_smooth); f("de_av_smooth", p.de_av_smooth); }
  if (p.fields.artificial_stress) f("R", p.R);
  if (p.fields.xsph) f("v_xsph", p.v_xsph);
  if (p.fields.av_switch) f("alpha_av", p.alpha_av);
  if (p.fields.friction) f("friction_power", p.friction_power);
  if (p.fields.plane_stress) f("thickness", p.thickness);
  if (p.fields.work_velocity) f("v_work", p.v_work);
}

template <class P, class F>
void visit_fields_checked(P& p, F&& f) {
  std::vector<std::string> seen;
  visit_fields(p, [&](const char* name, auto& v) {
    seen.emplace_back(name);
    f(name, v);
  });
  if (seen != p.allocated())
    throw std::logic_error("visit_fields does not list the fields Particles::allocated() names: update particles/field_visit.hpp");
}

}  // namespace sphlua
