// Turns run-time booleans (which effects a scene enables) into template
// arguments, once, when the pipeline is built:
//   dispatch_bools([&]<bool A, bool B>() { return make<A, B>(); }, a, b);
// An argument given as std::bool_constant<B> is known at compile time: only
// that branch is instantiated (effects compiled out, pipeline/compiled_effects.hpp).
#pragma once

#include <type_traits>

namespace sphlua {

// declared first: each overload's recursion must see the other (no ADL here)
template <bool... Bs, class F, bool B, class... Rest>
auto dispatch_bools(F&& f, std::bool_constant<B>, Rest... rest);

template <bool... Bs, class F>
auto dispatch_bools(F&& f) {
  return f.template operator()<Bs...>();
}

template <bool... Bs, class F, class... Rest>
auto dispatch_bools(F&& f, bool b, Rest... rest) {
  if (b) return dispatch_bools<Bs..., true>(f, rest...);
  return dispatch_bools<Bs..., false>(f, rest...);
}

template <bool... Bs, class F, bool B, class... Rest>
auto dispatch_bools(F&& f, std::bool_constant<B>, Rest... rest) {
  return dispatch_bools<Bs..., B>(f, rest...);
}

}  // namespace sphlua
