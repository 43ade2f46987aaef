// The field list of `sphlua --list-fields`, the body of docs/fields.md.
#pragma once
#include <ostream>

namespace sphlua::lua {

void print_field_list(std::ostream& out);

}  // namespace sphlua::lua
