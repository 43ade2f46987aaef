// The sandbox for untrusted decks. A sandboxed deck runs in a Lua state whose
// allocator has a memory bound, with an instruction-count hook, and with
// standard libraries reduced to what cannot reach outside the process: no
// programs, no native code, no binary chunks, and file access only below the
// deck's folder (read) and the output directory (read and write), checked
// after resolving symlinks and "..".
//
// The Sandbox object is the allocator's user data, so binding code finds it
// from any lua_State (Sandbox::of) without touching DeckContext.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>

#include "deck.hpp"

struct lua_State;

namespace sphlua::lua {

class Sandbox {
 public:
  // `deck` and `out_dir` as in DeckConfig (out_dir empty: nothing writable).
  Sandbox(const SandboxConfig& config, const std::string& deck, const std::string& out_dir);
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  // A new Lua state with the bounded allocator, the hook and the reduced
  // libraries. The Sandbox must outlive it.
  lua_State* new_state();

  // The sandbox of a state made by new_state, nullptr for any other state.
  static Sandbox* of(lua_State* L);

  // The instruction budget of one callback (on_step hook, shape predicate,
  // velocity function): a fresh budget for its duration, the caller's
  // restored afterwards (so callbacks do not eat the top level's budget).
  class CallbackScope {
   public:
    explicit CallbackScope(lua_State* L);
    ~CallbackScope();
    CallbackScope(const CallbackScope&) = delete;
    CallbackScope& operator=(const CallbackScope&) = delete;

   private:
    Sandbox* sandbox_;
    lua_State* L_;
    long long saved_used_;
    bool saved_in_callback_;
    int saved_binding_depth_;
  };

  // While C++ code of the binding runs, Lua allocations never fail: a memory
  // error would longjmp over its destructors. The bound is enforced again at
  // the next allocation of Lua code (a binding call may overshoot it by what
  // it builds, e.g. the table of s:values()).
  class BindingScope {
   public:
    explicit BindingScope(lua_State* L) : sandbox_(Sandbox::of(L)) {
      if (sandbox_) ++sandbox_->binding_depth_;
    }
    ~BindingScope() {
      if (sandbox_) --sandbox_->binding_depth_;
    }
    BindingScope(const BindingScope&) = delete;
    BindingScope& operator=(const BindingScope&) = delete;

   private:
    Sandbox* sandbox_;
  };

  // Throws DeckError(Sandbox) if filling `bounds` at `dx` could make more
  // particles than the bound allows.
  void check_particles(double estimate, const std::string& body) const;

  // Rewrites a failure message of the deck: a Lua "not enough memory" caused
  // by the bound becomes the bound's message. Returns whether the failure is
  // the sandbox's doing (a refused call or an exceeded bound).
  bool explain(std::string& message) const;

  const SandboxConfig& config() const { return config_; }

  // Internal (used by the hook, the allocator and the library wrappers).
  void* allocate(void* ptr, std::size_t osize, std::size_t nsize);
  void count(lua_State* L);
  // "" when `path` may be opened (for writing if `write`), else why not.
  std::string refusal(const std::string& function, const std::string& path, bool write) const;
  void note_violation(const std::string& message) { violation_ = message; }
  const std::filesystem::path& deck_dir() const { return deck_dir_; }

 private:
  SandboxConfig config_;
  std::string deck_;                // as given, for messages
  std::filesystem::path deck_dir_;  // canonical
  std::filesystem::path out_dir_;   // weakly canonical, empty if none
  std::size_t in_use_ = 0;
  bool memory_tripped_ = false;
  long long used_ = 0;  // instructions of the current budget
  bool in_callback_ = false;
  int binding_depth_ = 0;  // BindingScopes alive (Lua code called back from one resets it)
  std::string violation_;  // the last refusal or exceeded bound
};

// "-- sphlua: sandbox" among the deck's first lines (before any code: after
// an optional "#!" line, blank lines and other comments; letter case and
// spaces free, the colon optional): the deck asks for the sandbox before any
// of its code runs. A line that reads as the marker but is not one
// ("-- sphlua: sandbox off", "-- sphlua: sandboxed"), or the marker after the
// first line of code, is a problem: the runner refuses the deck rather than
// run it unsandboxed against its author's intent.
struct SandboxMarker {
  bool enabled = false;
  int line = 0;         // of the problem
  std::string problem;  // "" if none
  std::string text;     // the line
};
SandboxMarker read_sandbox_marker(const std::string& source);
bool deck_requests_sandbox(const std::string& source);  // read_sandbox_marker(source).enabled

}  // namespace sphlua::lua
