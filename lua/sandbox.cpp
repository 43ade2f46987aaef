#include "sandbox.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>
#include <lua.hpp>

#include "errors.hpp"

namespace sphlua::lua {

namespace fs = std::filesystem;

namespace {

constexpr long long kTick = 1000;             // instructions between two hook calls
constexpr std::size_t kReserve = 1u << 20;    // granted once the bound is hit, to report it

void* sandbox_alloc(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
  return static_cast<Sandbox*>(ud)->allocate(ptr, osize, nsize);
}

void count_hook(lua_State* L, lua_Debug*) {
  if (Sandbox* s = Sandbox::of(L)) s->count(L);
}

long long tick(const SandboxConfig& c) { return std::clamp<long long>(c.instructions, 1, kTick); }

int panic(lua_State* L) {
  const char* m = lua_tostring(L, -1);
  std::fprintf(stderr, "sphlua: unprotected Lua error: %s\n", m ? m : "(not a string)");
  return 0;  // Lua aborts
}

// Raises "<file:line>: sandbox: <text>" and remembers it as the violation.
// Only C strings are alive here: lua_error skips C++ destructors.
[[noreturn]] void raise(lua_State* L, Sandbox& sandbox, const char* text) {
  luaL_where(L, 1);
  lua_pushstring(L, "sandbox: ");
  lua_pushstring(L, text);
  lua_concat(L, 3);
  sandbox.note_violation(lua_tostring(L, -1));
  lua_error(L);
  std::abort();  // not reached
}

Sandbox& sandbox_of(lua_State* L) { return *Sandbox::of(L); }  // only installed in sandboxed states

// A standard function the sandbox removes. Upvalue 1: its name, 2: why.
int refused(lua_State* L) {
  const char* name = lua_tostring(L, lua_upvalueindex(1));
  const char* why = lua_tostring(L, lua_upvalueindex(2));
  lua_pushfstring(L, "%s is not allowed (%s); a deck that needs it must run outside the sandbox", name, why);
  raise(L, sandbox_of(L), lua_tostring(L, -1));
}

// __index of the placeholder `debug` table.
int refused_debug(lua_State* L) {
  lua_pushfstring(L, "debug.%s is not allowed (the debug library could lift the sandbox's bounds and reach any "
                     "value); a deck that needs it must run outside the sandbox",
                  luaL_tolstring(L, 2, nullptr));
  raise(L, sandbox_of(L), lua_tostring(L, -1));
}

void refuse(lua_State* L, int table, const char* field, const char* name, const char* why) {
  lua_pushstring(L, name);
  lua_pushstring(L, why);
  lua_pushcclosure(L, refused, 2);
  lua_setfield(L, table, field);
}

// Raises unless `path` may be opened by `function` (for writing if `write`).
void check_path(lua_State* L, const char* function, const char* path, bool write) {
  Sandbox& s = sandbox_of(L);
  bool ok = false;
  {
    const std::string why = s.refusal(function, path, write);
    if (why.empty())
      ok = true;
    else
      lua_pushlstring(L, why.data(), why.size());
  }
  if (!ok) raise(L, s, lua_tostring(L, -1));
}

// What a path-checked wrapper checks before calling the original function.
enum class PathRule { Open, ReadArg1, InputArg1, OutputArg1, WriteArg1, WriteArgs12 };

// Upvalues: 1 the original function, 2 its name, 3 the PathRule.
int path_checked(lua_State* L) {
  const char* name = lua_tostring(L, lua_upvalueindex(2));
  const auto rule = static_cast<PathRule>(lua_tointeger(L, lua_upvalueindex(3)));
  switch (rule) {
    case PathRule::Open: {
      const char* path = luaL_checkstring(L, 1);
      const char* mode = luaL_optstring(L, 2, "r");
      check_path(L, name, path, !(std::strcmp(mode, "r") == 0 || std::strcmp(mode, "rb") == 0));
      break;
    }
    case PathRule::ReadArg1:  // io.lines(): stdin
      if (!lua_isnoneornil(L, 1)) check_path(L, name, luaL_checkstring(L, 1), false);
      break;
    case PathRule::InputArg1:
    case PathRule::OutputArg1:
      if (lua_type(L, 1) == LUA_TSTRING) check_path(L, name, lua_tostring(L, 1), rule == PathRule::OutputArg1);
      break;
    case PathRule::WriteArg1: check_path(L, name, luaL_checkstring(L, 1), true); break;
    case PathRule::WriteArgs12:
      check_path(L, name, luaL_checkstring(L, 1), true);
      check_path(L, name, luaL_checkstring(L, 2), true);
      break;
  }
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

void wrap_path(lua_State* L, int table, const char* field, const char* name, PathRule rule) {
  lua_getfield(L, table, field);
  lua_pushstring(L, name);
  lua_pushinteger(L, static_cast<lua_Integer>(rule));
  lua_pushcclosure(L, path_checked, 3);
  lua_setfield(L, table, field);
}

// load(chunk [, name [, mode [, env]]]) with mode "t" only. Upvalue 1: the original.
int text_load(lua_State* L) {
  if (!lua_isnoneornil(L, 3) && std::strcmp(luaL_checkstring(L, 3), "t") != 0)
    raise(L, sandbox_of(L), lua_pushfstring(L, "load with mode '%s' is not allowed: binary chunks are refused, "
                                         "only text (mode 't')", lua_tostring(L, 3)));
  if (lua_gettop(L) < 3) lua_settop(L, 3);  // an absent env (4) stays absent
  lua_pushliteral(L, "t");
  lua_replace(L, 3);
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

// Loads a text chunk from a checked file; leaves the function (or raises).
void load_checked_file(lua_State* L, const char* function, const char* path) {
  check_path(L, function, path, false);
  if (luaL_loadfilex(L, path, "t") != LUA_OK) lua_error(L);
}

int checked_dofile(lua_State* L) {
  if (lua_isnoneornil(L, 1)) raise(L, sandbox_of(L), "dofile needs a file name (reading code from stdin is not allowed)");
  const char* path = luaL_checkstring(L, 1);
  lua_settop(L, 1);
  load_checked_file(L, "dofile", path);
  lua_call(L, 0, LUA_MULTRET);
  return lua_gettop(L) - 1;
}

// loadfile(name [, mode [, env]]): returns the chunk, or nil and the message.
int checked_loadfile(lua_State* L) {
  if (lua_isnoneornil(L, 1)) raise(L, sandbox_of(L), "loadfile needs a file name (reading code from stdin is not allowed)");
  const char* path = luaL_checkstring(L, 1);
  if (!lua_isnoneornil(L, 2) && std::strcmp(luaL_checkstring(L, 2), "t") != 0)
    raise(L, sandbox_of(L), "loadfile with a mode other than 't' is not allowed: binary chunks are refused");
  const bool has_env = !lua_isnone(L, 3);
  check_path(L, "loadfile", path, false);
  if (luaL_loadfilex(L, path, "t") != LUA_OK) {
    luaL_pushfail(L);
    lua_insert(L, -2);
    return 2;
  }
  if (has_env) {
    lua_pushvalue(L, 3);
    if (!lua_setupvalue(L, -2, 1)) lua_pop(L, 1);
  }
  return 1;
}

// require(name): Lua modules from the deck's folder only ("a.b" -> a/b.lua or
// a/b/init.lua), loaded as text. No C modules, no package.path.
int deck_require(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  lua_settop(L, 1);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);  // 2
  if (lua_getfield(L, 2, name) != LUA_TNIL && lua_toboolean(L, -1)) return 1;
  lua_pop(L, 1);
  bool found = false;
  {
    std::string base = name;
    std::replace(base.begin(), base.end(), '.', '/');
    const fs::path dir = sandbox_of(L).deck_dir();
    const std::string candidates[2] = {(dir / (base + ".lua")).string(), (dir / base / "init.lua").string()};
    for (const std::string& c : candidates) {
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) {
        lua_pushlstring(L, c.data(), c.size());  // 3
        found = true;
        break;
      }
    }
    if (!found) {
      const std::string m = fmt::format(
          "module '{}' not found: the sandbox loads Lua modules from the deck's folder only (tried {} and {}); "
          "C modules and package.path are not available",
          name, candidates[0], candidates[1]);
      lua_pushlstring(L, m.data(), m.size());
    }
  }
  if (!found) raise(L, sandbox_of(L), lua_tostring(L, -1));
  const char* file = lua_tostring(L, 3);
  load_checked_file(L, "require", file);  // 4
  lua_pushvalue(L, 1);
  lua_pushvalue(L, 3);
  lua_call(L, 2, 1);
  if (!lua_isnil(L, -1)) lua_setfield(L, 2, name);
  else lua_pop(L, 1);
  if (lua_getfield(L, 2, name) == LUA_TNIL) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
    lua_pushvalue(L, -1);
    lua_setfield(L, 2, name);
  }
  lua_pushvalue(L, 3);
  return 2;
}

// os.setlocale() only as a query: the locale is process-wide and would change
// how the engine formats its output.
int query_setlocale(lua_State* L) {
  if (!lua_isnoneornil(L, 1)) raise(L, sandbox_of(L), "os.setlocale may only query the locale (it is process-wide)");
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

void restrict_libraries(lua_State* L) {
  lua_pushglobaltable(L);
  const int G = lua_gettop(L);
  lua_pushcfunction(L, checked_dofile);
  lua_setfield(L, G, "dofile");
  lua_pushcfunction(L, checked_loadfile);
  lua_setfield(L, G, "loadfile");
  lua_getfield(L, G, "load");
  lua_pushcclosure(L, text_load, 1);
  lua_setfield(L, G, "load");
  lua_pushcfunction(L, deck_require);
  lua_setfield(L, G, "require");

  // package: only `loaded` (the registry's) and a refusing loadlib.
  lua_createtable(L, 0, 3);
  const int package = lua_gettop(L);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
  lua_setfield(L, package, "loaded");
  refuse(L, package, "loadlib", "package.loadlib", "no native code in the sandbox");
  lua_pushliteral(L, "");
  lua_setfield(L, package, "cpath");
  // A string, as outside the sandbox, so decks that extend it still run;
  // require never reads it (it loads from the deck's folder only).
  lua_pushliteral(L, "");
  lua_setfield(L, package, "path");
  lua_setfield(L, G, "package");

  lua_newtable(L);
  lua_createtable(L, 0, 1);
  lua_pushcfunction(L, refused_debug);
  lua_setfield(L, -2, "__index");
  lua_pushliteral(L, "sandbox");
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);
  lua_setfield(L, G, LUA_DBLIBNAME);

  lua_getfield(L, G, LUA_STRLIBNAME);
  refuse(L, lua_gettop(L), "dump", "string.dump", "binary chunks are refused");
  lua_pop(L, 1);

  lua_getfield(L, G, LUA_OSLIBNAME);
  const int os = lua_gettop(L);
  refuse(L, os, "execute", "os.execute", "no programs in the sandbox");
  refuse(L, os, "exit", "os.exit", "the deck may not end the process");
  refuse(L, os, "getenv", "os.getenv", "the environment may hold secrets");
  refuse(L, os, "tmpname", "os.tmpname", "no files outside the deck's folder and the output directory");
  wrap_path(L, os, "remove", "os.remove", PathRule::WriteArg1);
  wrap_path(L, os, "rename", "os.rename", PathRule::WriteArgs12);
  lua_getfield(L, os, "setlocale");
  lua_pushcclosure(L, query_setlocale, 1);
  lua_setfield(L, os, "setlocale");
  lua_pop(L, 1);

  lua_getfield(L, G, LUA_IOLIBNAME);
  const int io = lua_gettop(L);
  refuse(L, io, "popen", "io.popen", "no programs in the sandbox");
  refuse(L, io, "tmpfile", "io.tmpfile", "no files outside the deck's folder and the output directory");
  wrap_path(L, io, "open", "io.open", PathRule::Open);
  wrap_path(L, io, "lines", "io.lines", PathRule::ReadArg1);
  wrap_path(L, io, "input", "io.input", PathRule::InputArg1);
  wrap_path(L, io, "output", "io.output", PathRule::OutputArg1);
  lua_pop(L, 1);

  lua_pop(L, 1);  // G
}

// `p` made absolute and normal, symlinks resolved as far as it exists.
fs::path resolved(const fs::path& p, std::error_code& ec) {
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (!r.empty() && !r.has_filename()) r = r.parent_path();  // no trailing "/"
  return r;
}

bool inside(const fs::path& root, const fs::path& p) {
  if (root.empty()) return false;
  const auto [r, q] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
  (void)q;
  return r == root.end();
}

}  // namespace

Sandbox::Sandbox(const SandboxConfig& config, const std::string& deck, const std::string& out_dir)
    : config_(config), deck_(deck) {
  std::error_code ec;
  fs::path dir = fs::path(deck).parent_path();
  deck_dir_ = resolved(dir.empty() ? fs::path(".") : dir, ec);
  if (!out_dir.empty()) out_dir_ = resolved(out_dir, ec);
}

lua_State* Sandbox::new_state() {
  lua_State* L = lua_newstate(sandbox_alloc, this);
  if (!L) return nullptr;
  lua_atpanic(L, panic);
  static const luaL_Reg libraries[] = {
      {LUA_GNAME, luaopen_base},          {LUA_TABLIBNAME, luaopen_table},
      {LUA_STRLIBNAME, luaopen_string},   {LUA_MATHLIBNAME, luaopen_math},
      {LUA_OSLIBNAME, luaopen_os},        {LUA_IOLIBNAME, luaopen_io},
      {LUA_COLIBNAME, luaopen_coroutine}, {LUA_UTF8LIBNAME, luaopen_utf8},
  };  // no package (replaced), no debug (it could remove the hook or reach any value)
  for (const luaL_Reg& lib : libraries) {
    luaL_requiref(L, lib.name, lib.func, 1);
    lua_pop(L, 1);
  }
  restrict_libraries(L);
  lua_sethook(L, count_hook, LUA_MASKCOUNT, static_cast<int>(tick(config_)));
  return L;
}

Sandbox* Sandbox::of(lua_State* L) {
  void* ud = nullptr;
  return lua_getallocf(L, &ud) == sandbox_alloc ? static_cast<Sandbox*>(ud) : nullptr;
}

void* Sandbox::allocate(void* ptr, std::size_t osize, std::size_t nsize) {
  const std::size_t old = ptr ? osize : 0;  // without ptr, osize is a type tag
  if (nsize == 0) {
    std::free(ptr);
    in_use_ -= old;
    return nullptr;
  }
  if (nsize > old && binding_depth_ == 0) {
    const double limit = config_.memory_mb * 1048576.0 + (memory_tripped_ ? double(kReserve) : 0.0);
    if (double(in_use_ - old) + double(nsize) > limit) {
      memory_tripped_ = true;
      return nullptr;  // Lua collects garbage, retries, then raises "not enough memory"
    }
  }
  void* p = std::realloc(ptr, nsize);
  if (p) in_use_ = in_use_ - old + nsize;
  return p;
}

void Sandbox::count(lua_State* L) {
  used_ += tick(config_);
  if (used_ <= config_.instructions) return;
  // From now on every instruction of this thread fails, so a deck cannot
  // catch the error with pcall and carry on looping.
  lua_sethook(L, count_hook, LUA_MASKCOUNT, 1);
  luaL_where(L, 0);  // in a hook, level 0 is the running Lua function
  lua_pushfstring(L,
                  "sandbox: %s exceeded its bound of %I Lua instructions%s (raise it with "
                  "--sandbox-instructions N)",
                  in_callback_ ? "a callback (sim:on_step, shape predicate or velocity function)"
                               : "the deck's top level",
                  static_cast<lua_Integer>(config_.instructions), in_callback_ ? " per call" : "");
  lua_concat(L, 2);
  violation_ = lua_tostring(L, -1);
  lua_error(L);
}

Sandbox::CallbackScope::CallbackScope(lua_State* L) : sandbox_(Sandbox::of(L)), L_(L) {
  if (!sandbox_) return;
  saved_used_ = sandbox_->used_;
  saved_in_callback_ = sandbox_->in_callback_;
  saved_binding_depth_ = sandbox_->binding_depth_;
  sandbox_->binding_depth_ = 0;  // the callback is Lua code: bounded again
  sandbox_->used_ = 0;
  sandbox_->in_callback_ = true;
}

Sandbox::CallbackScope::~CallbackScope() {
  if (!sandbox_) return;
  sandbox_->used_ = saved_used_;
  sandbox_->in_callback_ = saved_in_callback_;
  sandbox_->binding_depth_ = saved_binding_depth_;
  lua_sethook(L_, count_hook, LUA_MASKCOUNT, static_cast<int>(tick(sandbox_->config_)));
}

void Sandbox::check_particles(double estimate, const std::string& site_and_body) const {
  if (!(estimate <= config_.particles))
    throw DeckError(ErrorKind::Sandbox,
                    fmt::format("{}sandbox: the lattice would hold about {:.3g} particles, above the bound of {:.3g} "
                                "(raise it with --sandbox-particles N)",
                                site_and_body, estimate, config_.particles));
}

bool Sandbox::explain(std::string& message) const {
  const std::string oom = "not enough memory";
  if (memory_tripped_) {
    const auto at = message.find(oom);
    if (at != std::string::npos) {
      // Lua reports it without a location (no message handler runs for it).
      message.replace(at, oom.size(),
                      fmt::format("{}sandbox: the deck's Lua memory exceeded its bound of {:g} MB (raise it with "
                                  "--sandbox-memory MB)",
                                  at == 0 ? deck_ + ": " : std::string(), config_.memory_mb));
      return true;
    }
  }
  return !violation_.empty() && message.find(violation_) != std::string::npos;
}

std::string Sandbox::refusal(const std::string& function, const std::string& path, bool write) const {
  std::error_code ec;
  const fs::path p = resolved(path, ec);
  if (!ec && (inside(out_dir_, p) || (!write && inside(deck_dir_, p)))) return {};
  const std::string out = out_dir_.empty() ? std::string("(none)") : out_dir_.string();
  if (write)
    return fmt::format("{}('{}') refused: a sandboxed deck writes only in the output directory {}", function, path,
                       out);
  return fmt::format("{}('{}') refused: a sandboxed deck reads only in its folder {} and the output directory {}",
                     function, path, deck_dir_.string(), out);
}

SandboxMarker read_sandbox_marker(const std::string& source) {
  std::string_view s = source;
  if (s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  SandboxMarker out;
  bool header = true;  // still before any code: a "#!" line, blank lines and "--" comments
  int number = 0;
  while (!s.empty() || number == 0) {
    const auto end = s.find('\n');
    std::string_view line = s.substr(0, end);
    s = end == std::string_view::npos ? std::string_view() : s.substr(end + 1);
    ++number;
    std::string_view rest = line;
    while (!rest.empty() && blank(rest.front())) rest.remove_prefix(1);
    while (!rest.empty() && blank(rest.back())) rest.remove_suffix(1);
    const bool comment = rest.substr(0, 2) == "--";
    const bool shebang = number == 1 && !line.empty() && line[0] == '#';
    // "-- sphlua[:] sandbox...": the marker, or a line meant as it.
    bool marker = false, meant = false;
    if (comment) {
      std::string_view w = rest.substr(2);
      auto skip = [&] { while (!w.empty() && blank(w.front())) w.remove_prefix(1); };
      auto word = [&](std::string_view expected) {
        if (w.size() < expected.size()) return false;
        for (std::size_t k = 0; k < expected.size(); ++k)
          if (lower(w[k]) != expected[k]) return false;
        w.remove_prefix(expected.size());
        return true;
      };
      skip();
      if (word("sphlua")) {
        skip();
        if (!w.empty() && w.front() == ':') w.remove_prefix(1);
        skip();
        if (word("sandbox")) {
          meant = true;
          marker = w.empty();
        }
      }
    }
    if (meant) {
      if (marker && header) {
        out.enabled = true;
      } else if (out.problem.empty()) {
        out.line = number;
        out.problem = marker ? "the sandbox marker comes after the deck's first line of code, too late to take effect"
                             : "this line reads as a sandbox marker but is not one";
        out.text = std::string(rest);
      }
    }
    if (!(shebang || rest.empty() || comment)) header = false;
    if (end == std::string_view::npos) break;
  }
  return out;
}

bool deck_requests_sandbox(const std::string& source) { return read_sandbox_marker(source).enabled; }

}  // namespace sphlua::lua
