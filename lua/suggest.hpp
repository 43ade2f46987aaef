// "Did you mean" for misspelt option, parameter, field and series names.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace sphlua::lua {

// Optimal string alignment distance (Levenshtein plus adjacent transposition,
// so "alpah" is one edit from "alpha"), ignoring ASCII case.
int edit_distance(const std::string& a, const std::string& b);

// The closest of `known` to `word`, if it is close enough to be a likely typo.
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& known);

// "(did you mean 'alpha'? known: alpha, beta, eta)", or "(known: ...)" without
// a close match, or "(none known)" when `known` is empty. `known` is sorted here.
std::string suggestion(const std::string& word, std::vector<std::string> known);

// "a, b, c"
std::string join(const std::vector<std::string>& words, const char* separator = ", ");

}  // namespace sphlua::lua
