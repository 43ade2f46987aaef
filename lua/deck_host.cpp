// The host API of sphlua/deck.hpp over DeckRunner: a Deck's recipe becomes a
// DeckConfig, a DeckRunner runs it in a Lua state of its own, and the record
// and the engines of its simulations become the DeckResult.
#include <charconv>
#include <exception>
#include <filesystem>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>
#include <sphlua/deck.hpp>

#include "deck_runner.hpp"
#include "parallel/threads.hpp"
#include "suggest.hpp"
#include "summary.hpp"

namespace sphlua {

namespace {

template <class Map>
std::vector<std::string> keys_of(const Map& map) {
  std::vector<std::string> names;
  for (const auto& entry : map) names.push_back(entry.first);
  return names;
}

std::string listed(const std::vector<std::string>& names) {
  return names.empty() ? "none" : lua::join(names);
}

template <class E>
[[noreturn]] void raise(E error, std::shared_ptr<const DeckResult> partial) {
  error.set_partial(std::move(partial));
  throw error;
}

[[noreturn]] void throw_typed(DeckErrorKind kind, const std::string& message, std::shared_ptr<const DeckResult> partial) {
  switch (kind) {
    case DeckErrorKind::Usage: raise(DeckUsageError(message), std::move(partial));
    case DeckErrorKind::Syntax: raise(DeckSyntaxError(message), std::move(partial));
    case DeckErrorKind::Option: raise(DeckOptionError(message), std::move(partial));
    case DeckErrorKind::Script: raise(DeckScriptError(message), std::move(partial));
    case DeckErrorKind::Run: raise(DeckRunError(message), std::move(partial));
    case DeckErrorKind::Sandbox: raise(DeckSandboxError(message), std::move(partial));
    case DeckErrorKind::Output: raise(DeckOutputError(message), std::move(partial));
    case DeckErrorKind::Interrupted: raise(DeckInterruptedError(message), std::move(partial));
  }
  raise(DeckError(kind, message), std::move(partial));
}

// The engine's thread count is the calling thread's (an OpenMP setting of
// each thread): a run on its own count leaves the caller's as it was.
class ThreadCount {
 public:
  explicit ThreadCount(int n) : saved_(n > 0 ? sphlua::threads() : 0) {
    if (n > 0) set_threads(n);
  }
  ~ThreadCount() {
    if (saved_ > 0) set_threads(saved_);
  }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;

 private:
  int saved_;
};

DeckResult collect(lua::DeckRunner& runner, const std::ostringstream& printed) {
  DeckResult result;
  static_cast<DeckRecord&>(result) = runner.record();
  result.running = false;  // however it ended, the deck is no longer running
  result.simulations = runner.take_simulations();
  result.printed = printed.str();
  return result;
}

}  // namespace

const Series& SimulationResult::series(const std::string& name) const {
  const auto& all = engine_->series();
  const auto it = all.find(name);
  if (it == all.end())
    throw std::out_of_range("simulation '" + name_ + "' recorded no series '" + name + "' (recorded: " +
                            listed(keys_of(all)) + ")");
  return it->second;
}

double DeckResult::metric(const std::string& name) const {
  const auto it = metrics.find(name);
  if (it == metrics.end())
    throw std::out_of_range(deck + " reported no metric '" + name + "' (reported: " + listed(keys_of(metrics)) + ")");
  return it->second;
}

const SimulationResult& DeckResult::simulation(const std::string& name) const {
  if (name.empty() && !simulations.empty()) return simulations.back();
  for (const SimulationResult& s : simulations)
    if (s.name() == name) return s;
  std::vector<std::string> names;
  for (const SimulationResult& s : simulations) names.push_back(s.name());
  throw std::out_of_range(deck + " ran no simulation" + (name.empty() ? "" : " '" + name + "'") + " (ran: " +
                          listed(names) + ")");
}

std::string DeckResult::summary_json() const {
  // replace: a message may carry invalid UTF-8 (as write_summary does)
  return lua::summary_json(*this).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string DeckResult::parameters_json() const { return lua::parameters_json(*this).dump(2); }

std::string DeckResult::summary_text() const {
  std::ostringstream out;
  lua::print_summary(out, *this);
  return out.str();
}

void DeckResult::write_summary(const std::string& file) const { lua::write_summary(file, *this); }

Deck Deck::from_source(std::string source, std::string name) {
  Deck deck(std::move(name));
  deck.source_ = std::move(source);
  return deck;
}

Deck& Deck::set(const std::string& name, std::string value) {
  for (auto& entry : overrides_)
    if (entry.first == name) {
      entry.second = std::move(value);
      return *this;
    }
  overrides_.emplace_back(name, std::move(value));
  return *this;
}

Deck& Deck::set(const std::string& name, double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;  // shortest text that reads back the same
  return set(name, std::string(text, end));
}

Deck& Deck::set(const std::string& name, bool value) { return set(name, std::string(value ? "true" : "false")); }

Deck& Deck::arguments(const std::vector<std::string>& name_value) {
  for (const std::string& a : name_value) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      if (usage_error_.empty()) usage_error_ = "'" + a + "' is not a parameter override; write name=value";
      continue;
    }
    overrides_.emplace_back(a.substr(0, eq), a.substr(eq + 1));
  }
  return *this;
}

Deck& Deck::function(const std::string& name, HostFunction f) {
  if (name.empty()) throw std::invalid_argument("Deck::function: a host function needs a name");
  for (auto& entry : functions_)
    if (entry.first == name) {
      entry.second = std::move(f);
      return *this;
    }
  functions_.emplace_back(name, std::move(f));
  return *this;
}

Deck& Deck::on_step(long every, StepHook hook) {
  if (every < 1) throw std::invalid_argument("Deck::on_step: every must be at least 1 step");
  hooks_.emplace_back(every, std::move(hook));
  return *this;
}

DeckResult Deck::run() const {
  if (!usage_error_.empty()) throw DeckUsageError(usage_error_);
  lua::DeckConfig cfg;
  cfg.path = path_;
  cfg.source = source_;
  cfg.overrides = overrides_;
  cfg.out_dir = out_dir_;
  cfg.dry_run = dry_run_ || parameters_only_;
  cfg.stop_at_params = parameters_only_;
  cfg.progress = progress_;
  cfg.steps = steps_;
  cfg.restart = restart_;
  cfg.max_particles = max_particles_;
  cfg.max_memory_mb = max_memory_mb_;
  cfg.particles_spelling = particles_spelling_;
  cfg.memory_spelling = memory_spelling_;
  cfg.functions = functions_;
  cfg.hooks = hooks_;
  if (sandbox_) {
    cfg.sandbox.enabled = true;
    cfg.sandbox.instructions = sandbox_->instructions;
    cfg.sandbox.memory_mb = sandbox_->memory_mb;
    cfg.sandbox.particles = sandbox_->particles;
  }
  if (!out_dir_.empty() && !cfg.dry_run) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir_, ec);
    if (ec) throw DeckOutputError("cannot create output directory '" + out_dir_ + "': " + ec.message());
  }

  const ThreadCount threads(threads_);
  std::ostringstream printed;
  lua::DeckRunner runner(std::move(cfg), printed);
  try {
    runner.run();
  } catch (const DeckError& e) {
    if (const std::exception_ptr host = runner.host_exception()) std::rethrow_exception(host);
    throw_typed(e.kind(), e.what(), std::make_shared<const DeckResult>(collect(runner, printed)));
  } catch (const std::exception& e) {
    if (const std::exception_ptr host = runner.host_exception()) std::rethrow_exception(host);
    const std::string message = std::string("sphlua: internal error: ") + e.what();
    auto partial = std::make_shared<DeckResult>(collect(runner, printed));
    partial->internal_error = message;
    std::throw_with_nested(DeckInternalError(message, std::move(partial)));
  }
  return collect(runner, printed);
}

}  // namespace sphlua
