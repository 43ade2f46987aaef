// Options of sim:body beyond the shape and velocity: the lattice
// (body_lattice.cpp) and the initial thermodynamic state (body_state.cpp).
#pragma once
#include <lua.hpp>

#include "api/scene.hpp"
#include "geometry/lattice.hpp"
#include "materials/initial_state.hpp"
#include "options.hpp"

namespace sphlua::lua {

// lattice = "hexagonal" | { kind = ..., rotation = ... }; absent: the
// axis-aligned cubic default. dx is the body's (nearest-neighbour) spacing.
LatticeSpec read_lattice(OptionReader& opt, int dim, double dx);

// rho, e, p, T: each a number or a function(x, y, z) -> number. Reads the
// keys (functions stay on the Lua stack for evaluate_state) and refuses
// combinations the material cannot honour.
struct StateOptions {
  StateKeys keys;
  StateValues constant;     // the values given as numbers
  int fn_rho = 0, fn_e = 0, fn_p = 0, fn_T = 0;  // stack indices of the functions (0: a number)
};
StateOptions read_state(OptionReader& opt, lua_State* L, const MaterialSpec& material);

// Fills body.rho and body.e (one per particle) when any key was given;
// leaves them empty (the material's rho0, e = 0) otherwise.
void evaluate_state(lua_State* L, const StateOptions& s, const MaterialSpec& material, BodySpec& body,
                    const OptionReader& opt);

}  // namespace sphlua::lua
