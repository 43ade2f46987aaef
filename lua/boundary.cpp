#include "boundary.hpp"

#include <exception>
#include <stdexcept>

#include "api/simulation.hpp"
#include "context.hpp"

namespace sphlua::lua {

std::string where(lua_State* L, int level) {
  luaL_where(L, level);
  std::string site = lua_tostring(L, -1);
  lua_pop(L, 1);
  return site;
}

std::string site_name(const std::string& site) {
  if (site.size() >= 2 && site.compare(site.size() - 2, 2, ": ") == 0) return site.substr(0, site.size() - 2);
  return site.empty() ? "(unknown location)" : site;
}

namespace {

struct Message {
  ErrorKind kind;
  std::string text;
};

Message describe_current(lua_State* L, const char* function) {
  const std::string prefix = where(L) + function + ": ";
  try {
    throw;
  } catch (const DeckError& e) {
    return {e.kind(), e.what()};  // already complete (nested callbacks, run-level errors)
  } catch (const OptionError& e) {
    return {ErrorKind::Option, prefix + e.what()};
  } catch (const SceneError& e) {
    return {ErrorKind::Option, prefix + "option '" + e.option + "': " + e.what()};
  } catch (const RunError& e) {
    return {ErrorKind::Run, prefix + e.what()};
  } catch (const OutputError& e) {
    return {ErrorKind::Output, prefix + e.what()};
  } catch (const std::invalid_argument& e) {  // e.g. a geometry constructor refusing its input
    return {ErrorKind::Option, prefix + e.what()};
  } catch (const std::domain_error& e) {
    return {ErrorKind::Option, prefix + e.what()};
  } catch (const std::out_of_range& e) {
    return {ErrorKind::Option, prefix + e.what()};
  } catch (const std::exception& e) {
    return {ErrorKind::Script, prefix + e.what()};
  } catch (...) {
    return {ErrorKind::Script, prefix + "unknown C++ exception"};
  }
}

}  // namespace

ErrorKind push_current_exception(lua_State* L, const char* function) {
  try {
    throw;
  } catch (const DryRunStop&) {
    lua_pushlightuserdata(L, &dry_run_sentinel);
    return ErrorKind::Script;
  } catch (...) {
  }
  Message m = describe_current(L, function);
  lua_pushlstring(L, m.text.data(), m.text.size());
  return m.kind;
}

int raise_error(lua_State* L, ErrorKind kind) {
  DeckContext::get(L).note_error(kind, lua_tostring(L, -1));
  return lua_error(L);
}

}  // namespace sphlua::lua
