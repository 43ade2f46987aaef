// Everything a host of sphlua includes: the engine's API (a scene as plain
// data, the simulation, its step view; shapes and the lattice fill; the
// thread count) and decks run in process. docs/embedding.md shows each in use.
#pragma once
#include <sphlua/api/scene.hpp>
#include <sphlua/api/simulation.hpp>
#include <sphlua/deck.hpp>
#include <sphlua/geometry/shape.hpp>
#include <sphlua/parallel/threads.hpp>
#include <sphlua/version.hpp>
