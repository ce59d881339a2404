// The fragments of bonded ribbons: connected components of intact bonds (engine/bond.hpp),
// each with its mass, and its sieve size and longest dimension from its spheres' centres
// (pipeline/fragment_shape.hpp). Shared by the scenes that break bonded ribbons: the bonded
// mill, the drop test and the shear cell.
//
// Mass is conserved exactly: every sphere of a ribbon is in exactly one fragment, and a
// fragment's mass is its sphere count times the sphere mass.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "pipeline/sieve.hpp"

namespace rm {

class BondedRibbon;

struct RibbonFragment {
  int ribbon = -1;        // ribbon id given by the scene
  int fragment = -1;      // component id within the ribbon (fragmentLabels order)
  int spheres = 0;        // -
  double mass = 0;        // kg
  double sieve_size = 0;  // m, smallest square aperture it passes (fragment_shape.hpp)
  double longest = 0;     // m, largest extent, sphere surfaces included
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    // m, centre of mass
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, of the centre of mass
  std::vector<int> sphere_ids;                         // the ribbon's sphere ids, ascending
};

// The fragments of one ribbon now, in component order. With `shapes` false the sieve size and
// longest dimension are left 0 (they cost a direction search per fragment; a scene that only
// needs masses and labels every step skips it).
std::vector<RibbonFragment> ribbonFragments(const BondedRibbon& ribbon, int ribbonId,
                                            bool shapes = true);

// As the sieve model and `predict` see them.
std::vector<Fragment> sieveFragments(const std::vector<RibbonFragment>& fragments);

// ribbon,fragment,spheres,mass_kg,sieve_size_m,longest_m,x_m,y_m,z_m
std::string ribbonFragmentsCsv(const std::vector<RibbonFragment>& fragments);

}  // namespace rm
