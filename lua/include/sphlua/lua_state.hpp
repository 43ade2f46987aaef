// The deck API inside a Lua state the host owns: the same `sph` table the
// sphlua executable gives a deck, so that a deck runs in any Lua host. Lua's
// own headers are the host's; this one only names the state.
#pragma once

struct lua_State;

namespace sphlua {

// Pushes the `sph` table of state L, creating it (and the deck's context,
// which the state owns and frees when it closes) on the first call; later
// calls push the same table. It is what require "sphlua" returns, and it has
// two functions a deck run by the executable lacks (docs/embedding.md):
//   sph.configure{ params = { name = value, ... }, args = { "name=value", ... },
//                  out = DIR, steps = N, progress = BOOL, deck = NAME }
//     before sph.params: the overrides and the run's options;
//   sph.run_deck(path [, params [, options]]) -> result table
//     runs another deck in a Lua state of its own and returns its parameters,
//     metrics, stats and series; options: out, steps, threads, sandbox.
// No sandbox: code in the host's state is the host's to trust. A lua_CFunction:
// luaL_requiref(L, "sphlua", sphlua::open_deck_api, 1) makes require "sphlua"
// and the global `sphlua` give it; the module sphlua.so (lib/lua/5.4/) is this
// function behind luaopen_sphlua.
int open_deck_api(lua_State* L);

}  // namespace sphlua
