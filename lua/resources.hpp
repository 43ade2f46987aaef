// The bounds of an ordinary run: before a body is filled, its particles and
// the engine's memory for them are estimated from its shape (the shape's
// measure / dx^dim, a predicate's whole box: engine/geometry/shape.hpp) and
// bytes_per_particle (engine/api/simulation.hpp), summed over the deck's
// bodies (every simulation's engine lives until the deck ends), and the body
// is refused above the bound: --max-particles N if given, and a memory bound
// of --max-memory MB, or by default half of this machine's memory. Half:
// the estimate is of the engine's peak, and the rest is left to the system,
// its page cache and whatever else runs on the machine; a run that needs
// more is rare enough to ask for it by a flag.
#pragma once
#include <string>

#include "deck.hpp"
#include "geometry/shape.hpp"

namespace sphlua::lua {

struct DeckContext;
struct SimState;

// Physical memory (sysconf pages x page size), or the cgroup's memory.max
// if lower; 0 if unknown.
double machine_memory_bytes();

// "1.3 GB"
std::string bytes_text(double bytes);

// Adds the body's estimate to the deck's and throws OptionError (naming the
// estimate, the bound and the option that raises it) if the sum exceeds a bound.
// `predicate`: the estimate is a predicate's box (said so in the message).
void check_body_bounds(DeckContext& ctx, const SimState& sim, const std::string& body, const FillEstimate& estimate,
                       bool predicate);

}  // namespace sphlua::lua
