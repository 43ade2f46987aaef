// Strict reader of a deck's option table, the heart of "a typo is an error".
// Every read records its key as known; finish() then rejects whatever key the
// deck gave that no read asked for, with a did-you-mean from the known keys.
// Errors are OptionErrors (the boundary adds file:line and the function name).
#pragma once
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <lua.hpp>

#include "api/option_words.hpp"
#include "api/scene.hpp"
#include "errors.hpp"

namespace sphlua::lua {

// The interval a number option must lie in.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range at_least(double v) { return {v, std::numeric_limits<double>::infinity(), false, false}; }
  static Range fraction() { return {0.0, 1.0, true, false}; }  // (0, 1]

  bool contains(double v) const;
  std::string text() const;  // "> 0", ">= 1", "in (0, 1]"
};

class OptionReader {
 public:
  // Reads the table at `index` (which must be a table: checked here). `path`
  // is this table's dotted name inside the call's options, "" at top level.
  OptionReader(lua_State* L, int index, std::string path = {});

  // Present and not nil. Marks `key` as known whether present or not.
  bool has(const char* key);
  int type(const char* key);  // LUA_TNIL when absent
  // Present, without marking the key as known: for "this key belongs to another kind".
  bool given(const char* key) const;

  std::optional<double> number(const char* key, Range range = {});
  double number(const char* key, double fallback, Range range);
  double required_number(const char* key, Range range);
  std::optional<long long> integer(const char* key, Range range = {});
  std::optional<bool> boolean(const char* key);
  std::optional<std::string> string(const char* key);
  std::string required_string(const char* key);
  std::optional<Vec3> vector(const char* key, int max_len);
  std::optional<std::vector<std::string>> strings(const char* key);

  // An enumeration given as a string; the error lists the allowed strings.
  template <class E>
  std::optional<E> choice(const char* key, std::initializer_list<std::pair<const char*, E>> options) {
    const auto s = string(key);
    if (!s) return std::nullopt;
    std::vector<std::string> names;
    for (const auto& [name, value] : options) {
      if (*s == name) return value;
      names.emplace_back(name);
    }
    fail_choice(key, *s, names);
  }

  // An enumeration by the engine's own word table (api/option_words.hpp).
  template <class E, std::size_t N>
  std::optional<E> choice(const char* key, const OptionWord<E> (&words)[N]) {
    const auto s = string(key);
    if (!s) return std::nullopt;
    std::vector<std::string> names;
    for (const auto& w : words) {
      if (*s == w.word) return w.value;
      names.emplace_back(w.word);
    }
    fail_choice(key, *s, names);
  }

  // A word among `words` (the error lists them, with a did-you-mean).
  std::optional<std::string> one_of(const char* key, const std::vector<std::string>& words) {
    const auto s = string(key);
    if (!s) return std::nullopt;
    for (const auto& w : words)
      if (*s == w) return s;
    fail_choice(key, *s, words);
  }

  // Pushes the raw value of `key` (nil if absent) for the caller to convert;
  // the caller pops it. Marks the key as known.
  int push(const char* key);
  // Reader of the sub-table at `key` (must be a table). The sub-table is left
  // on the stack for the reader's lifetime.
  OptionReader table(const char* key);

  // Positional values, for calls like sph.union{a, b}: allows keys 1..n.
  long positional_count();
  void push_positional(long i);

  // "option 'viscosity.alpha'"
  std::string name(const char* key) const;
  // Throws OptionError("<name(key)> <message>").
  [[noreturn]] void fail(const char* key, const std::string& message) const;

  // Rejects every key that no read asked for. Call after all reads.
  void finish();

  lua_State* state() const { return L_; }

 private:
  [[noreturn]] void fail_choice(const char* key, const std::string& got,
                                const std::vector<std::string>& names) const;
  void mark(const char* key);

  lua_State* L_;
  int index_;
  std::string path_;
  std::vector<std::string> known_;
  bool positional_ = false;
  long n_positional_ = 0;
};

}  // namespace sphlua::lua
