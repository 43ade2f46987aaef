// A registered model's parameters from the deck's option table
// (models/registry.hpp), for materials and optional passes alike.
#pragma once
#include <string>
#include <vector>

#include "models/parameters.hpp"
#include "options.hpp"

namespace sphlua::lua {

// Reads the keys of `schema` (a number or one of its words; the types are
// checked here) and has the engine check them (check_params(): the one range
// check, defaults filled in); an error names the deck option. `who` opens the
// engine's own message ("material 'steel', linear EOS").
ModelParams read_params(OptionReader& t, const std::vector<ParamSpec>& schema, const std::string& who);

}  // namespace sphlua::lua
