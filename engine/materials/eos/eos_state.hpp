// What an equation of state returns (docs/formulation.md section 4): the
// pressure and the isentropic dP/drho at (rho, e). An EOS is a small value
// type with the contract of materials/eos/*.hpp: static kind, title,
// summary and params(); a constructor from its checked parameters and the
// material's rho0; operator()(rho, e); optionally energy_for_pressure(rho, p).
// models/builtin.cpp registers each with one line; the engine resolves the
// EOS once per material (a template argument of its pass), never per particle.
#pragma once
#include "core/types.hpp"

namespace sphlua {

struct EosState {
  Real p;
  Real dpdrho;  // isentropic; the sound speed squared for a strengthless material
};

}  // namespace sphlua
