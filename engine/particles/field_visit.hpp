// Every allocated per-particle field with its name (or its row of the field
// table), in table order, for code that must see all of them: checkpoints,
// the finiteness guard, reordering, ghost synchronisation.
#pragma once
#include "particles/particles.hpp"

namespace sphlua {

// f(info, vector) for each allocated field. P may be const.
template <class P, class F>
void visit_field_info(P& p, F&& f) {
  std::size_t row = 0;
#define SPHLUA_FIELD_VISIT(name, storage, owner, ...)          \
  if (p.fields.has(FieldOwner::owner)) f(kFieldTable[row], p.name); \
  ++row;
  SPHLUA_PARTICLE_FIELDS(SPHLUA_FIELD_VISIT)
#undef SPHLUA_FIELD_VISIT
}

// f(name, vector) for each allocated field.
template <class P, class F>
void visit_fields(P& p, F&& f) {
  visit_field_info(p, [&](const FieldInfo& info, auto& v) { f(info.name, v); });
}

}  // namespace sphlua
