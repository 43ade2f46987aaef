// The engine's memory per particle, estimated before a scene is filled
// (bytes_per_particle in api/simulation.hpp, with the scene's size): the
// part the pair list takes grows as the neighbour count, which the scene's
// `particles` bound (a particle has at most every other as a neighbour).
#pragma once

namespace sphlua {

double bytes_per_particle(int dim, double hdx, double skin, double particles);

}  // namespace sphlua
