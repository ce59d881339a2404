// How a sieve sees a DEM fragment: a rigid cluster of equal spheres.
//
// A fragment passes a square aperture of side a when it can be moved straight through it: when
// for some direction of travel d its shadow on the plane normal to d fits inside an a x a
// square (turned in that plane as it likes). The shadow of a sphere cluster is the union of
// discs of radius r around the projected centres, so the square it needs at in-plane angle t is
//   side(d, t) = max(range of the centres along u(t), range along v(t)) + 2 r,
// u, v orthonormal in the plane. The sieve size is the minimum of side(d, t) over d and t.
//
// This is the exact rule for a thin mesh, and it differs from "the second-largest dimension"
// where a fragment can pass diagonally: a flat strip two spheres wide (width 4r, thickness 2r)
// passes along its length with its width across the square's diagonal, at 2r + 2r/sqrt(2) =
// 3.41 r, not 4 r. For formula A (r = 0.9 mm) that is 3.07 mm, so it passes the paper's 3.35 mm
// outlet sieve, which the second-largest-dimension rule would deny it.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "pipeline/sieve.hpp"

namespace rm {

struct FragmentShape {
  double sieve_size = 0;  // m, smallest square aperture it passes by translation
  double longest = 0;     // m, largest extent in any direction, sphere surfaces included
  Eigen::Vector3d passage = Eigen::Vector3d::UnitZ();  // unit, a travel direction at sieve_size
};

// `centres` (m) of spheres of radius `radius` (m); throws std::invalid_argument on an empty
// cluster or a non-positive radius. The minimum is searched over 600 travel directions and
// refined locally to 1e-7 rad, so `sieve_size` is within about 1e-6 of the exact value relative
// to the fragment's size (tests/test_fragment_shape.cpp holds it against closed forms).
FragmentShape fragmentShape(const std::vector<Eigen::Vector3d>& centres, double radius);

// A sieve-model fragment of `mass` (kg) with this cluster's sieve size and longest dimension.
Fragment sievedFragment(const std::vector<Eigen::Vector3d>& centres, double radius, double mass);

}  // namespace rm
