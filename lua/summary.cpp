#include "summary.hpp"

#include <fstream>
#include <ostream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "parallel/threads.hpp"

namespace sphlua::lua {

namespace {

nlohmann::json to_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

std::string to_text(const ParamValue& v) {
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (auto d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  return std::get<std::string>(v);
}

}  // namespace

nlohmann::json summary_json(const DeckRecord& r) {
  const RunStats stats = r.stats.value_or(RunStats{});
  nlohmann::json j;
  j["deck"] = r.deck;
  j["sandbox"] = r.sandboxed;
  j["parameters"] = nlohmann::json::object();
  for (const auto& [name, value] : r.parameters) j["parameters"][name] = to_json(value);
  j["wall_time_s"] = stats.wall_time_s;
  j["steps"] = stats.steps;
  j["particles"] = stats.particles;
  j["threads"] = r.stats ? stats.threads : sphlua::threads();
  j["particle_steps_per_second"] = stats.particle_steps_per_second;
  j["pair_interactions_per_second"] = stats.pair_interactions_per_second;
  j["neighbour_rebuilds"] = stats.neighbour_rebuilds;
  j["t_final"] = stats.t_final;
  j["stop_reason"] = r.stats ? stats.stop_reason : std::string("error");
  j["pass_time_s"] = nlohmann::json::object();
  for (const auto& [pass, seconds] : stats.pass_time_s) j["pass_time_s"][pass] = seconds;
  j["metrics"] = nlohmann::json::object();
  for (const auto& [name, value] : r.metrics) j["metrics"][name] = value;
  // A stale summary must never pass for a good one: say how this run ended.
  const bool ok = r.stats.has_value() && r.deck_error.empty();
  j["status"] = ok ? "ok" : "error";
  if (!ok) j["error"] = !r.deck_error.empty() ? r.deck_error : r.run_error;
  return j;
}

void write_summary(const std::filesystem::path& file, const DeckRecord& record) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp);
    out << summary_json(record).dump(2) << '\n';
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw std::runtime_error("cannot write " + file.string() + ": " + ec.message());
}

void print_summary(std::ostream& out, const DeckRecord& r) {
  out << "== sphlua summary: " << r.deck << '\n';
  if (!r.parameters.empty()) {
    std::string line;
    for (const auto& [name, value] : r.parameters) line += (line.empty() ? "" : " ") + name + "=" + to_text(value);
    out << "   parameters  " << line << '\n';
  }
  if (r.stats) {
    const RunStats& s = *r.stats;
    out << fmt::format("   run         {} steps, {} particles, t = {:.6g} s, stopped by {}\n", s.steps, s.particles,
                       s.t_final, s.stop_reason.empty() ? "?" : s.stop_reason);
    out << fmt::format("   speed       {:.3g} particle-steps/s, {:.3g} pair interactions/s, wall {:.3g} s, {} thread{}\n",
                       s.particle_steps_per_second, s.pair_interactions_per_second, s.wall_time_s, s.threads,
                       s.threads == 1 ? "" : "s");
  } else if (r.run_attempted) {
    out << "   run         failed\n";
  }
  if (!r.metrics.empty()) {
    std::size_t width = 0;
    for (const auto& m : r.metrics) width = std::max(width, m.first.size());
    out << "   metrics\n";
    for (const auto& [name, value] : r.metrics) out << fmt::format("     {:<{}}  {:.8g}\n", name, width, value);
  }
}

}  // namespace sphlua::lua
