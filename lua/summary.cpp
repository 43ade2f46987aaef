#include "summary.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <ostream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>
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

const char* type_name(const ParamValue& v) {
  if (std::holds_alternative<bool>(v)) return "boolean";
  if (std::holds_alternative<long long>(v)) return "integer";
  if (std::holds_alternative<double>(v)) return "number";
  return "string";
}

}  // namespace

nlohmann::json parameters_json(const DeckRecord& r) {
  nlohmann::json j;
  j["deck"] = r.deck;
  j["parameters"] = nlohmann::json::object();
  for (const auto& [name, value] : r.parameters) j["parameters"][name] = {{"type", type_name(value)}, {"default", to_json(value)}};
  return j;
}

std::string summary_status(const DeckRecord& r) {
  if (r.running) return "running";
  if (!r.internal_error.empty()) return "internal_error";
  if (r.failure) return status_name(*r.failure);
  return "ok";
}

nlohmann::json summary_json(const DeckRecord& r) {
  const RunStats stats = r.stats.value_or(RunStats{});
  nlohmann::json j;
  j["deck"] = r.deck;
  // A summary must never pass for another run's or for a good one: say how this run ended.
  const std::string status = summary_status(r);
  j["status"] = status;
  if (status == "running") j["pid"] = static_cast<long>(::getpid());
  const std::string error = !r.internal_error.empty() ? r.internal_error : !r.deck_error.empty() ? r.deck_error : r.run_error;
  if (status != "ok" && status != "running" && !error.empty()) j["error"] = error;
  j["sandbox"] = r.sandboxed;
  j["parameters"] = nlohmann::json::object();
  for (const auto& [name, value] : r.parameters) j["parameters"][name] = to_json(value);
  // The step and time the run reached (where it failed or was stopped, if it did).
  j["steps"] = stats.steps;
  j["t_final"] = stats.t_final;
  j["failed_step"] = r.failed_step >= 0 ? nlohmann::json(r.failed_step) : nlohmann::json(nullptr);
  j["particles"] = stats.particles;
  j["threads"] = r.stats ? stats.threads : sphlua::threads();
  j["stop_reason"] = r.stats ? stats.stop_reason : std::string(status == "running" ? "" : "error");
  // What this process did (after --restart: since the checkpoint).
  j["restarted_from_step"] = stats.first_step;
  j["steps_run"] = stats.steps_run;
  j["wall_time_s"] = stats.wall_time_s;
  // CPU seconds (user + system, every thread) and peak resident memory of
  // this process so far: what a benchmark needs without an outside timer.
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) {
    auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    j["cpu_s"] = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    j["max_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  }
  j["particle_steps_per_second"] = stats.particle_steps_per_second;
  j["pair_interactions_per_second"] = stats.pair_interactions_per_second;
  j["neighbour_rebuilds"] = stats.neighbour_rebuilds;
  // Since step 0, through restarts.
  j["cumulative"] = {{"steps", stats.steps},
                     {"neighbour_rebuilds", stats.cumulative_neighbour_rebuilds},
                     {"wall_time_s", stats.cumulative_wall_time_s}};
  j["pass_time_s"] = nlohmann::json::object();
  for (const auto& [pass, seconds] : stats.pass_time_s) j["pass_time_s"][pass] = seconds;
  j["metrics"] = nlohmann::json::object();
  for (const auto& [name, value] : r.metrics) j["metrics"][name] = value;
  j["warnings"] = r.warnings;
  return j;
}

void write_summary(const std::filesystem::path& file, const DeckRecord& record) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp);
    // replace: a message or a stop reason may carry invalid UTF-8; never throw at the end of a run.
    out << summary_json(record).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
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
  const std::string status = summary_status(r);
  if (r.stats) {
    const RunStats& s = *r.stats;
    const std::string how = status == "ok" ? "stopped by " + (s.stop_reason.empty() ? std::string("?") : s.stop_reason)
                                           : status + (r.failed_step >= 0 ? " at step " + std::to_string(r.failed_step) : "");
    out << fmt::format("   run         {} steps, {} particles, t = {:.6g} s, {}\n", s.steps, s.particles, s.t_final, how);
    if (s.first_step > 0) out << fmt::format("   restart     from step {}: {} steps run here\n", s.first_step, s.steps_run);
    out << fmt::format("   speed       {:.3g} particle-steps/s, {:.3g} pair interactions/s, wall {:.3g} s, {} thread{}\n",
                       s.particle_steps_per_second, s.pair_interactions_per_second, s.wall_time_s, s.threads,
                       s.threads == 1 ? "" : "s");
  } else if (r.run_attempted) {
    out << "   run         " << status << "\n";
  }
  if (!r.metrics.empty()) {
    std::size_t width = 0;
    for (const auto& m : r.metrics) width = std::max(width, m.first.size());
    out << "   metrics\n";
    for (const auto& [name, value] : r.metrics) out << fmt::format("     {:<{}}  {:.8g}\n", name, width, value);
  }
}

}  // namespace sphlua::lua
