// Lattices a body can be filled with, and their orientation.
//
// dx is the nearest-neighbour spacing for every kind:
//   cubic      sites on a square (2-D) / cubic (3-D) grid, site volume dx^D
//              (the axis-aligned default, the only kind in 1-D);
//   hexagonal  2-D, rows dx apart along x, rows sqrt(3)/2 dx apart, every
//              other row shifted by dx/2: site area sqrt(3)/2 dx^2;
//   fcc        3-D face-centred cubic (cube edge sqrt(2) dx, 4 sites per
//              cube, 12 neighbours): site volume dx^3 / sqrt(2);
//   hcp        3-D hexagonal close packing: hexagonal layers stacked ABAB
//              along z, sqrt(2/3) dx apart (12 neighbours): dx^3 / sqrt(2).
//   shells     2-D and 3-D, concentric circles (2-D) or spheres (3-D) about
//              the origin, radii (k + 1/2) dx, each with the whole number of
//              sites nearest to its length / dx (2 pi r / dx) or area / dx^2
//              (4 pi r^2 / dx^2; a Fibonacci spiral, pole to pole): site
//              volume about dx^D. A disc or sphere centred on the origin
//              then has a round surface instead of the flat facets a grid
//              cuts from it (the bottom row of a grid disc is a flat punch
//              sqrt(8 R dx) wide where it meets a wall: docs/contact.md).
// fcc and hcp are the two densest packings of equal spheres: the fcc lattice
// has the cube's symmetry, hcp the hexagonal layers of the 2-D kind.
//
// A particle's mass is rho x the site volume (the volume the lattice gives
// each site, so that m / rho tiles the body), and its smoothing length is
// hdx x equivalent_spacing = hdx x (site volume)^(1/D): the spacing of the
// cubic lattice with the same number density. The kernel's support then
// holds as many neighbours as on today's cubic lattice at the same hdx
// (kernel sums such as sum_j V_j W_ij are sampled alike); h = hdx dx would
// give a close-packed body 15 % (2-D) or 41 % (3-D) more neighbours.
//
// Sites in the lattice's own frame, for integers i, j, l:
//   q = ((i + fx) cx, (j + fy) cy, (l + 1/2) cz),
// cubic fx = fy = 1/2; hexagonal fx = 1/2 + (j mod 2)/2; fcc cx = sqrt(2) dx,
// cy = cz = dx / sqrt(2), fx = 1/4 + ((j + l) mod 2)/2; hcp fx = 1/2 +
// (j mod 2)/2 + (l mod 2)/2, fy = 1/2 + (l mod 2)/3. World sites are
// origin + R q (R the rotation, about the origin), kept where the shape
// contains them (tested at the nudged site, as the axis-aligned fill does).
// A face of the shape's bounds through the origin thus has its first layer
// at least 0.35 dx inside (0.43 dx hexagonal, 0.5 dx cubic) before rotation.
// Shells: the sites of circle k at angles -90 + 360 i / N_k degrees (every
// circle has a site straight below the origin, in the lattice frame); those
// of sphere k at heights z_i = r (-1 + (2 i + 1) / N_k), azimuths i times the
// golden angle; then rotated about the origin like the other kinds.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "api/scene.hpp"

namespace sphlua {

class Shape;

enum class LatticeKind { Cubic, Hexagonal, Fcc, Hcp, Shells };

// Row-major 3 x 3 rotation matrix: world = R * lattice (not core/types.hpp's Mat3,
// which is Eigen's: geometry stays free of Eigen).
using Rotation = std::array<Vec3, 3>;

struct LatticeSpec {
  LatticeKind kind = LatticeKind::Cubic;
  double dx = 0.0;         // nearest-neighbour spacing
  Rotation rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  bool rotated = false;    // false: the identity (the axis-aligned fill of the default)
};

// cos and sin of an angle in degrees, exact (0, +-1) at multiples of 90
// degrees, so that a quarter turn maps a cubic lattice onto itself bitwise.
double cos_degrees(double degrees);
double sin_degrees(double degrees);
// Counter-clockwise in the x-y plane.
Rotation rotation_2d(double degrees);
// About `axis` (any length > 0) by `degrees`, right-handed (Rodrigues).
Rotation rotation_axis_angle(const Vec3& axis, double degrees);
// About the fixed x axis by ax, then y by ay, then z by az: R = Rz Ry Rx.
Rotation rotation_xyz(double ax, double ay, double az);
bool is_identity(const Rotation& r);

// "cubic" | "hexagonal" | "fcc" | "hcp" | "shells"; the deck's word for cubic in 2-D is "square".
const char* lattice_kind_name(LatticeKind kind, int dim);
bool lattice_kind_allowed(LatticeKind kind, int dim);
double lattice_site_volume(LatticeKind kind, int dim, double dx);
double lattice_equivalent_spacing(LatticeKind kind, int dim, double dx);

// Sites of the lattice inside `shape`. A cubic, unrotated spec gives exactly
// lattice_fill(shape, dim, dx, origin) (shape.hpp). Order: lattice-frame x
// fastest, then y, then z. Throws std::invalid_argument for a kind the
// dimension does not have, a bad dx or origin, or too many sites.
std::vector<Vec3> lattice_fill(const Shape& shape, int dim, const LatticeSpec& lattice, const Vec3& origin);

}  // namespace sphlua
