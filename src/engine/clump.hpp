// Rigid clumps of spheres: the clumped-sphere ribbon (paper 2.1, Fig. 5).
//
// A ribbon (its spheres and frame: engine/ribbon.hpp) is one rigid body whose shape is a
// btCompoundShape of touching, non-overlapping spheres in a single-layer square grid. Its mass,
// centre and principal inertia are computed exactly from the spheres here (Bullet's compound
// inertia is a bounding-box estimate).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "engine/body.hpp"
#include "engine/ribbon.hpp"

class btCompoundShape;
class btSphereShape;

namespace rm {

struct MassProperties {
  double mass = 0;                                               // kg
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();              // m, in the frame of the input
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();             // kg m^2, about the centre
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();   // kg m^2, ascending
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns, right-handed
};

// Exact mass properties of a union of non-overlapping solid spheres of one density: each
// sphere contributes m = rho 4/3 pi r^3 and 2/5 m r^2 about its centre, moved to the common
// centre with the parallel-axis theorem.
MassProperties sphereUnionMassProperties(const std::vector<Eigen::Vector3d>& centres,
                                         const std::vector<double>& radii, double density);

// One shape shared by every ribbon of a kind (Bullet bodies can share shapes).
class ClumpTemplate {
 public:
  explicit ClumpTemplate(const RibbonSpec& spec);
  ~ClumpTemplate();
  ClumpTemplate(const ClumpTemplate&) = delete;
  ClumpTemplate& operator=(const ClumpTemplate&) = delete;

  Shape* shape() const;  // the compound of the clump's spheres
  const MassProperties& massProperties() const { return props_; }
  const RibbonSpec& spec() const { return spec_; }
  // Sphere centres in the body (principal) frame, the frame Bullet's body uses.
  const std::vector<Eigen::Vector3d>& bodyFrameCentres() const { return bodyCentres_; }
  // Rotation from the body (principal) frame to the ribbon frame.
  const Eigen::Matrix3d& ribbonFromBody() const { return props_.principal_axes; }

 private:
  RibbonSpec spec_;
  MassProperties props_;
  std::vector<Eigen::Vector3d> bodyCentres_;
  std::unique_ptr<btSphereShape> sphere_;
  std::unique_ptr<btCompoundShape> compound_;
};

}  // namespace rm
