#include "api/engine_impl.hpp"

namespace sphlua {
template class Engine<3>;
}  // namespace sphlua
