#include "resources.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "api/memory_estimate.hpp"
#include "context.hpp"

namespace sphlua::lua {

namespace {
constexpr double kMemoryShare = 0.5;  // of the machine's memory, when --max-memory is not given (resources.hpp)
}

double machine_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  double bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
  // A container's limit (cgroup v2) is the machine a run actually has.
  std::ifstream in("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (in >> limit && limit != "max") {
    try {
      const double cap = std::stod(limit);
      if (cap > 0 && (bytes == 0 || cap < bytes)) bytes = cap;
    } catch (const std::exception&) {
    }
  }
  return bytes;
}

std::string bytes_text(double bytes) {
  static const char* const units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000 && u < 6) {
    bytes /= 1000;
    ++u;
  }
  return fmt::format("{:.3g} {}", bytes, units[u]);
}

void check_body_bounds(DeckContext& ctx, const SimState& sim, const std::string& body, const FillEstimate& estimate,
                       bool predicate) {
  const int dim = sim.scene.dim;
  double simulation_particles = estimate.particles;  // the neighbours a particle can have: its simulation's
  for (const auto& b : sim.scene.bodies) simulation_particles += static_cast<double>(b.count >= 0 ? b.count : static_cast<long>(b.x.size()));
  const double per_particle = bytes_per_particle(dim, sim.scene.hdx, sim.scene.neighbour_skin, simulation_particles);
  const double particles = ctx.estimated_particles + estimate.particles;
  const double bytes = ctx.estimated_bytes + estimate.particles * per_particle;
  const bool others = ctx.estimated_particles > 0;
  const std::string what = fmt::format(
      "body '{}': about {:.3g} particles ({}){}", body, estimate.particles,
      predicate ? fmt::format("its predicate's box / dx^{}: any site in the box may be inside", dim)
                : fmt::format("its shape's {} / dx^{}", dim == 1 ? "length" : dim == 2 ? "area" : "volume", dim),
      others ? fmt::format(", {:.3g} with the deck's other bodies", particles) : std::string());
  const DeckConfig& cfg = ctx.config;
  if (cfg.max_particles > 0 && !(particles <= cfg.max_particles))
    throw OptionError(fmt::format("{}: above the bound of {:.3g} particles ({}). Coarsen dx, or raise the bound with {}",
                                  what, cfg.max_particles, cfg.particles_spelling, cfg.particles_spelling));
  double bound = 0;
  std::string whose;
  if (cfg.max_memory_mb > 0) {
    bound = cfg.max_memory_mb * 1e6;
    // The host's own spelling with the value in it: "--max-memory 1", "Deck::max_memory(1)".
    whose = cfg.memory_spelling;
    const auto at = whose.rfind("MB");
    if (at != std::string::npos) whose.replace(at, 2, fmt::format("{:g}", cfg.max_memory_mb));
  } else if (cfg.max_particles <= 0) {
    const double machine = machine_memory_bytes();
    bound = machine > 0 ? kMemoryShare * machine : 0.0;
    whose = "half of this machine's " + bytes_text(machine);
  }
  if (bound > 0 && !(bytes <= bound))
    throw OptionError(fmt::format("{}, for which the engine needs about {} ({} per particle in {}-D): above the memory "
                                  "bound of {} ({}). Coarsen dx, or raise the bound with {} (or give {})",
                                  what, bytes_text(bytes), bytes_text(per_particle), dim, bytes_text(bound), whose,
                                  cfg.memory_spelling, cfg.particles_spelling));
  ctx.estimated_particles = particles;
  ctx.estimated_bytes = bytes;
}

}  // namespace sphlua::lua
