// Run summary as JSON. JSON travels as text so that nlohmann::json stays out
// of the engine's public headers (the engine links it privately).
#pragma once
#include <string>

#include "api/simulation.hpp"
#include "io/atomic_file.hpp"

namespace sphlua {

// Serialised object with keys wall_time_s, steps, particles,
// particle_steps_per_second, pair_interactions_per_second, t_final,
// stop_reason, pass_time_s (object: pass name -> seconds). Non-finite numbers
// become null (JSON has no NaN). `indent` < 0: one line.
std::string run_stats_json(const RunStats& stats, int indent = 2);

// Checks that `json_text` is valid JSON (std::invalid_argument if not),
// pretty-prints it and writes it atomically with a trailing newline.
// std::runtime_error naming the path if the file cannot be written.
void write_summary_json(const std::string& path, const std::string& json_text);

}  // namespace sphlua
