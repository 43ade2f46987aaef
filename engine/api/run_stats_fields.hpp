// Every figure of a RunStats by name, in one list: the JSON of a run
// (io/summary_json.cpp), the table sim:run() returns to a deck and the
// Python module's dict are made from it, so they name the same figures
// the same way. f(name, value) is called with a double, a long, an int, a
// std::string or (pass_time_s) a std::map<std::string, double>.
#pragma once
#include "simulation.hpp"  // beside it, here and where it is installed

namespace sphlua {

template <class F>
void visit_run_stats(const RunStats& s, F&& f) {
  f("wall_time_s", s.wall_time_s);
  f("steps", s.steps);
  f("steps_run", s.steps_run);
  f("first_step", s.first_step);
  f("particles", s.particles);
  f("particle_steps_per_second", s.particle_steps_per_second);
  f("pair_interactions_per_second", s.pair_interactions_per_second);
  f("t_final", s.t_final);
  f("stop_reason", s.stop_reason);
  f("threads", s.threads);
  f("neighbour_rebuilds", s.neighbour_rebuilds);
  f("cumulative_neighbour_rebuilds", s.cumulative_neighbour_rebuilds);
  f("cumulative_wall_time_s", s.cumulative_wall_time_s);
  f("pass_time_s", s.pass_time_s);
}

}  // namespace sphlua
