#include "io/summary_json.hpp"

#include "api/run_stats_fields.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace sphlua {

std::string run_stats_json(const RunStats& stats, int indent) {
  nlohmann::json j = nlohmann::json::object();
  visit_run_stats(stats, [&](const char* name, const auto& value) { j[name] = value; });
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
