#include "options.hpp"

#include <algorithm>
#include <cmath>

#include "convert.hpp"
#include "suggest.hpp"

namespace sphlua::lua {

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::text() const {
  const bool bounded_lo = std::isfinite(lo), bounded_hi = std::isfinite(hi);
  if (bounded_lo && bounded_hi)
    return "in " + std::string(lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (hi_open ? ")" : "]");
  if (bounded_lo) return (lo_open ? "> " : ">= ") + number_text(lo);
  if (bounded_hi) return (hi_open ? "< " : "<= ") + number_text(hi);
  return "any number";
}

OptionReader::OptionReader(lua_State* L, int index, std::string path)
    : L_(L), index_(lua_absindex(L, index)), path_(std::move(path)) {
  if (lua_type(L_, index_) != LUA_TTABLE) {
    if (path_.empty())
      throw OptionError("expects a table of options { name = value, ... }, got " + type_name(L_, index_));
    throw OptionError("option '" + path_ + "' must be a table, got " + type_name(L_, index_));
  }
}

void OptionReader::mark(const char* key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

std::string OptionReader::name(const char* key) const {
  return "option '" + (path_.empty() ? std::string(key) : path_ + "." + key) + "'";
}

void OptionReader::fail(const char* key, const std::string& message) const {
  throw OptionError(name(key) + " " + message);
}

void OptionReader::fail_choice(const char* key, const std::string& got,
                               const std::vector<std::string>& names) const {
  std::string allowed;
  for (std::size_t i = 0; i < names.size(); ++i) allowed += (i ? ", '" : "'") + names[i] + "'";
  std::string message = "must be one of " + allowed + ", got '" + got + "'";
  if (auto c = closest(got, names)) message += " (did you mean '" + *c + "'?)";
  fail(key, message);
}

int OptionReader::push(const char* key) {
  mark(key);
  if (!lua_checkstack(L_, 4)) throw OptionError("option tables nested too deeply");
  lua_pushstring(L_, key);
  return lua_rawget(L_, index_);
}

int OptionReader::type(const char* key) {
  const int t = push(key);
  lua_pop(L_, 1);
  return t;
}

bool OptionReader::has(const char* key) { return type(key) != LUA_TNIL; }

bool OptionReader::given(const char* key) const {
  lua_pushstring(L_, key);
  const bool present = lua_rawget(L_, index_) != LUA_TNIL;
  lua_pop(L_, 1);
  return present;
}

std::optional<double> OptionReader::number(const char* key, Range range) {
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  const double v = to_number(L_, -1, name(key));
  lua_pop(L_, 1);
  if (!range.contains(v)) fail(key, "must be " + range.text() + ", got " + number_text(v));
  return v;
}

double OptionReader::number(const char* key, double fallback, Range range) {
  return number(key, range).value_or(fallback);
}

double OptionReader::required_number(const char* key, Range range) {
  if (auto v = number(key, range)) return *v;
  throw OptionError("missing required " + name(key) + " (a number " + range.text() + ")");
}

std::optional<long long> OptionReader::integer(const char* key, Range range) {
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  int is_int = 0;
  const lua_Integer v = lua_tointegerx(L_, -1, &is_int);  // accepts 10.0, refuses 10.5
  const bool is_number = lua_type(L_, -1) == LUA_TNUMBER;
  const std::string got = is_number ? number_text(lua_tonumber(L_, -1)) : type_name(L_, -1);
  lua_pop(L_, 1);
  if (!is_number || !is_int) fail(key, "must be an integer, got " + got);
  if (!range.contains(static_cast<double>(v))) fail(key, "must be " + range.text() + ", got " + got);
  return static_cast<long long>(v);
}

std::optional<bool> OptionReader::boolean(const char* key) {
  const int t = push(key);
  const std::string got = type_name(L_, -1);
  const bool v = lua_toboolean(L_, -1);
  lua_pop(L_, 1);
  if (t == LUA_TNIL) return std::nullopt;
  if (t != LUA_TBOOLEAN) fail(key, "must be true or false, got " + got);
  return v;
}

std::optional<std::string> OptionReader::string(const char* key) {
  const int t = push(key);
  if (t == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  if (t != LUA_TSTRING) {  // no silent number-to-string conversion
    const std::string got = type_name(L_, -1);
    lua_pop(L_, 1);
    fail(key, "must be a string, got " + got);
  }
  std::string v = lua_tostring(L_, -1);
  lua_pop(L_, 1);
  return v;
}

std::string OptionReader::required_string(const char* key) {
  if (auto v = string(key)) return *v;
  throw OptionError("missing required " + name(key) + " (a string)");
}

std::optional<Vec3> OptionReader::vector(const char* key, int max_len) {
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  const Vec3 v = to_vector(L_, -1, max_len, name(key));
  lua_pop(L_, 1);
  return v;
}

std::optional<std::vector<std::string>> OptionReader::strings(const char* key) {
  const int t = push(key);
  if (t == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  if (t != LUA_TTABLE) {
    const std::string got = type_name(L_, -1);
    lua_pop(L_, 1);
    fail(key, "must be an array of strings, got " + got);
  }
  std::vector<std::string> out;
  const auto n = static_cast<lua_Integer>(lua_rawlen(L_, -1));
  for (lua_Integer i = 1; i <= n; ++i) {
    if (lua_rawgeti(L_, -1, i) != LUA_TSTRING) {
      const std::string got = type_name(L_, -1);
      lua_pop(L_, 2);
      fail(key, "must be an array of strings, element " + std::to_string(i) + " is a " + got);
    }
    out.emplace_back(lua_tostring(L_, -1));
    lua_pop(L_, 1);
  }
  long keys = 0;
  lua_pushnil(L_);
  while (lua_next(L_, -2)) {
    ++keys;
    lua_pop(L_, 1);
  }
  lua_pop(L_, 1);
  if (keys != n) fail(key, "must be a plain array of strings (no named keys)");
  return out;
}

OptionReader OptionReader::table(const char* key) {
  push(key);  // stays on the stack: the sub-reader refers to it
  return OptionReader(L_, -1, path_.empty() ? std::string(key) : path_ + "." + key);
}

long OptionReader::positional_count() {
  positional_ = true;
  n_positional_ = static_cast<long>(lua_rawlen(L_, index_));
  return n_positional_;
}

void OptionReader::push_positional(long i) {
  if (!lua_checkstack(L_, 4)) throw OptionError("too many positional values");
  lua_rawgeti(L_, index_, i);
}

void OptionReader::finish() {
  std::vector<std::string> unknown;
  bool stray_positional = false;
  lua_pushnil(L_);
  while (lua_next(L_, index_)) {
    lua_pop(L_, 1);  // value
    if (lua_type(L_, -1) == LUA_TSTRING) {
      const char* key = lua_tostring(L_, -1);  // a string key: no in-place conversion
      if (std::find(known_.begin(), known_.end(), key) == known_.end()) unknown.emplace_back(key);
    } else if (lua_isinteger(L_, -1)) {
      const lua_Integer i = lua_tointeger(L_, -1);
      if (!positional_ || i < 1 || i > n_positional_) stray_positional = true;
    } else {
      stray_positional = true;
    }
  }
  if (!unknown.empty()) {
    std::sort(unknown.begin(), unknown.end());  // table order is random between runs
    std::string message = "unknown option '" + unknown.front() + "'";
    if (!path_.empty()) message.append(" in '").append(path_).append("'");
    message.append(" ").append(suggestion(unknown.front(), known_));
    if (unknown.size() > 1) {
      message += "; also unknown:";
      for (std::size_t i = 1; i < unknown.size(); ++i) message.append(" '").append(unknown[i]).append("'");
    }
    throw OptionError(message);
  }
  if (stray_positional) {
    std::string message = positional_ ? "unexpected non-name key" : "unexpected value without a name";
    if (!path_.empty()) message.append(" in '").append(path_).append("'");
    throw OptionError(message + " (options are written name = value)");
  }
}

}  // namespace sphlua::lua
