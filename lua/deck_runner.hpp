// Loads and runs one deck in a fresh Lua state: what Deck::run (the host
// API, sphlua/deck.hpp) and the tests build on.
#pragma once
#include <exception>
#include <iosfwd>
#include <memory>
#include <vector>

#include "deck.hpp"
#include "errors.hpp"

struct lua_State;

namespace sphlua::lua {

struct DeckContext;
class Sandbox;

class DeckRunner {
 public:
  // `out` receives what the deck's run prints through the binding (the
  // --dry-run description); Lua's own print goes to stdout.
  DeckRunner(DeckConfig config, std::ostream& out);
  ~DeckRunner();
  DeckRunner(const DeckRunner&) = delete;
  DeckRunner& operator=(const DeckRunner&) = delete;

  // Runs the deck to its end (or to sim:run() in dry-run mode). Throws
  // DeckError with a complete message; record() stays valid either way.
  void run();

  const DeckRecord& record() const;

  // After run(): the simulations that reached sim:run(), each with its
  // engine (the Lua state no longer reaches them), for a DeckResult.
  std::vector<SimulationResult> take_simulations();
  // What a host's step callback threw, if one did.
  std::exception_ptr host_exception() const;

 private:
  void fail(ErrorKind kind, const std::string& message);

  std::unique_ptr<DeckContext> ctx_;
  std::unique_ptr<Sandbox> sandbox_;  // only for sandboxed decks; outlives L_ (its allocator)
  lua_State* L_ = nullptr;
};

}  // namespace sphlua::lua
