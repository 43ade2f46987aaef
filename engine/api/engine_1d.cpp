#include "api/engine_impl.hpp"

namespace sphlua {
template class Engine<1>;
}  // namespace sphlua
