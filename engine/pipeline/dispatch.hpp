// Turns run-time booleans (which effects a scene enables) into template
// arguments, once, when the pipeline is built:
//   dispatch_bools([&]<bool A, bool B>() { return make<A, B>(); }, a, b);
#pragma once

namespace sphlua {

template <bool... Bs, class F>
auto dispatch_bools(F&& f) {
  return f.template operator()<Bs...>();
}

template <bool... Bs, class F, class... Rest>
auto dispatch_bools(F&& f, bool b, Rest... rest) {
  if (b) return dispatch_bools<Bs..., true>(f, rest...);
  return dispatch_bools<Bs..., false>(f, rest...);
}

}  // namespace sphlua
