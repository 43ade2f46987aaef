// One sph.simulation{} of a deck: the scene being filled in by the build phase,
// then the engine built from it by sim:run(). Owned by the DeckContext so that it
// outlives every Lua handle that refers to it by id.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "api/simulation.hpp"

namespace sphlua::lua {

struct HookEntry {
  long every = 1;
  int ref = 0;        // registry reference to the Lua function
  std::string site;   // "file:line: " of the sim:on_step call
};

// sim:checkpoint{...}: when to write checkpoints and the deck's save/restore functions.
struct CheckpointEntry {
  bool enabled = false;
  double every = 0, every_wall = 0;
  int keep = 2;
  int save_ref = -2, restore_ref = -2;  // LUA_NOREF unless given
  std::string site;
};

struct SimState {
  int id = 0;
  std::string name;
  std::string site;                         // "file:line: " of sph.simulation
  SceneSpec scene;
  std::map<int, int> material_slot;         // deck material id -> index in scene.materials
  std::vector<std::string> body_sites;      // parallel to scene.bodies
  std::vector<HookEntry> hooks;
  CheckpointEntry checkpoint;
  // Deck option path (as SceneError::option names it) -> call site that set it.
  std::map<std::string, std::string> option_sites;
  std::unique_ptr<Simulation> engine;       // set by sim:run()
  std::optional<RunStats> stats;            // of its run, once completed
  bool run_started = false;
  std::string hook_error;                   // a callback's Lua error, if one stopped the run
  int view_ref = -2;                        // LUA_NOREF (-2) until a hook needs the view
};

}  // namespace sphlua::lua
