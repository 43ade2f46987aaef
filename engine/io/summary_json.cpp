#include "io/summary_json.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace sphlua {

std::string run_stats_json(const RunStats& stats, int indent) {
  nlohmann::json j;
  j["wall_time_s"] = stats.wall_time_s;
  j["steps"] = stats.steps;
  j["particles"] = stats.particles;
  j["particle_steps_per_second"] = stats.particle_steps_per_second;
  j["pair_interactions_per_second"] = stats.pair_interactions_per_second;
  j["neighbour_rebuilds"] = stats.neighbour_rebuilds;
  j["t_final"] = stats.t_final;
  j["stop_reason"] = stats.stop_reason;
  j["pass_time_s"] = nlohmann::json::object();
  for (const auto& [pass, secs] : stats.pass_time_s) j["pass_time_s"][pass] = secs;
  // replace: a stop reason from a hook may carry invalid UTF-8; don't throw at the end of a run.
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

void write_summary_json(const std::string& path, const std::string& json_text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument("summary for " + path + " is not valid JSON: " + e.what());
  }
  write_text_atomic(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace sphlua
