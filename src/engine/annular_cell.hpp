// The rig of an annular shear cell (paper 2.6, Fig. 8): a rotating base and a lid held against
// rotation, both with radial gripping ridges, built behind the Bullet boundary.
//
// World frame: the cell's axis is z (up), the base's floor top is the plane z = 0.
// - Base (kinematic, one compound body, turned about z by the scene's PrescribedMotion): the
//   floor, `ridges` radial ridges standing on it from the inner to the outer radius, and two
//   cylindrical walls (polygons of `wall_segments` thin boxes) bounding the annulus.
// - Lid (dynamic, one compound body): an annular plate (segments) with the same ridges
//   hanging from its underside. It is free only to translate along z (Bullet's linear factor
//   (0, 0, 1), angular factor 0): the stopper arm holds its rotation, its rim its centring.
//   Its radial extent is the annulus less `lid_clearance` at each wall, so it never touches
//   the walls. Bullet does not test the lid against the base (a compound-compound pair of
//   hundreds of boxes cost more than all the fragments together); instead the lid stops where
//   its ridge tips reach the base's ridge tops (stopLid(), after each step), as the real lid
//   rides on the base's teeth once the layer under it is gone.
//
// The ridges model the grooved gripping rings: the paper gives the 2.5 mm pitch only, so a
// ridge is a radial box `ridge_width` wide and `ridge_height` high (RidgeSpec), one every
// `pitch` along the median circle.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "engine/body.hpp"
#include "engine/body_tag.hpp"

class btCompoundShape;
class btBoxShape;

namespace rm {

class PhysicsWorld;

struct RidgeSpec {
  double pitch = 2.5e-3;   // m, along the median circle (paper 2.6: 2.5 mm groove pitch)
  double width = 0.5e-3;   // m, tangential width of a ridge (our choice: a fifth of the pitch)
  double height = 0.5e-3;  // m, our choice: deep enough to hold a 0.9 mm-radius sphere's side,
                           // shallow enough that a sphere lies in a groove on its floor
};

struct AnnularCellGeometry {
  double inner_radius = 60e-3;    // m (Ajax cell, paper 2.6)
  double outer_radius = 80e-3;    // m
  double wall_height = 8e-3;      // m, above the floor
  int wall_segments = 180;        // -, boxes per cylindrical wall (and per lid ring)
  double lid_clearance = 0.3e-3;  // m, radial gap between the lid and each wall
  double lid_thickness = 2e-3;    // m, the lid plate (its ridges hang below it)
  RidgeSpec ridges;               // on the base and on the lid alike
  int ridgeCount() const;         // round(2 pi r_median / pitch)
  double medianRadius() const { return 0.5 * (inner_radius + outer_radius); }
  double annulusArea() const;  // m^2, pi (R_o^2 - R_i^2)
};

class AnnularCellRig {
 public:
  // Adds the base (tag `baseTag`) and the lid (tag `lidTag`, mass `lidMass` kg) to `world`;
  // the lid's ridge tips start at height `lidRidgeTipZ` (m). The world must outlive the rig.
  AnnularCellRig(PhysicsWorld& world, const AnnularCellGeometry& geometry, BodyTag baseTag,
                 BodyTag lidTag, double lidMass, double lidRidgeTipZ);
  ~AnnularCellRig();
  AnnularCellRig(const AnnularCellRig&) = delete;
  AnnularCellRig& operator=(const AnnularCellRig&) = delete;

  Body* base() const { return base_; }
  Body* lid() const { return lid_; }
  const AnnularCellGeometry& geometry() const { return geometry_; }
  double lidMass() const { return lidMass_; }

  // m, height of the lid's ridge tips (its lowest points), and its vertical velocity (m/s).
  double lidRidgeTipZ() const;
  double lidVelocityZ() const;
  // Pushes the lid down with `force` N in the next step (forces are cleared after each step).
  void pressLid(double force) const;
  // After a step: a lid whose ridge tips went below the base's ridge tops is put back on them
  // with no downward velocity. Returns whether it had to be (the lid rests on the base).
  bool stopLid() const;

  // N m, the z torque (about the cell axis) on the base from its contacts in the step just
  // taken (impulses / dt, normal and friction). The drive does -torque * omega of work.
  double baseTorqueZ(double dt) const;

  // Base angles (rad) of each ridge's centre line; the lid's ridges sit at the same angles.
  std::vector<double> ridgeAngles() const;

 private:
  PhysicsWorld& world_;
  AnnularCellGeometry geometry_;
  double lidMass_;
  double lidTipOffset_ = 0;  // m, lid ridge tip height below the lid body's origin
  std::vector<std::unique_ptr<btBoxShape>> boxes_;
  std::unique_ptr<btCompoundShape> baseShape_, lidShape_;
  Body* base_ = nullptr;
  Body* lid_ = nullptr;
};

// Takes bodies out of the simulation (sieved away) without destroying them: they are removed
// from Bullet's world, so nothing touches them and they no longer move, but their owner
// (a BondedRibbon) still holds and later destroys them. Bonds still joining them to each other
// act on frozen states and change nothing.
void retireBody(PhysicsWorld& world, Body* body);

}  // namespace rm
