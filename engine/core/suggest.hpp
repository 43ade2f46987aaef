// "Did you mean" for misspelt option, parameter, field, member and series
// names: the engine's own messages (an unknown output field) and the Lua
// layer's (options, parameters, the step view's members) make them alike.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sphlua {

// Optimal string alignment distance (Levenshtein plus adjacent transposition,
// so "alpah" is one edit from "alpha"), ignoring ASCII case.
int edit_distance(const std::string& a, const std::string& b);

// The likeliest of `known` meant by `word`: a known synonym ("t" for
// "time", "timestep" for "dt"), else the closest by edit distance if it is
// close enough to be a typo, else the one name `word` begins ("kin" for
// "kinetic_energy"; none when it begins several).
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& known);

// "(did you mean 'alpha'? known: alpha, beta, eta)", or "(known: ...)" without
// a close match, or "(none known)" when `known` is empty. `known` is sorted
// and each name given once.
std::string suggestion(const std::string& word, std::vector<std::string> known);

// The same with the known names in groups, each sorted under its label:
// "(did you mean 'time'? fields: dt, step, time; methods: max, min)".
// Empty groups are left out.
std::string suggestion_in_groups(const std::string& word,
                                 const std::vector<std::pair<std::string, std::vector<std::string>>>& groups);

// "a, b, c"
std::string join(const std::vector<std::string>& words, const char* separator = ", ");

}  // namespace sphlua
