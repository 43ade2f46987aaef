// The built-in equations of state (docs/formulation.md section 4), one file
// each under materials/eos/; the registry (models/builtin.cpp) lists them.
#pragma once
#include "materials/eos/ideal_gas.hpp"
#include "materials/eos/linear.hpp"
#include "materials/eos/mie_grueneisen.hpp"
#include "materials/eos/tait.hpp"
