// The model list of `sphlua --list-models`, the body of docs/models.md.
#pragma once
#include <ostream>

namespace sphlua::lua {

void print_model_list(std::ostream& out);

}  // namespace sphlua::lua
