#include "api/engine_impl.hpp"

namespace sphlua {
template class Engine<2>;
}  // namespace sphlua
