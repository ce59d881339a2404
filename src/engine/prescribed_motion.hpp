// A kinematic body moved along a prescribed path: the mill's bars, the bend test's blade, the
// shear cell's base.
//
// Bullet moves a kinematic body to its motion-state pose at the start of each step and gives
// it the velocity of the pose change over the step before, so contacts see the surface's true
// velocity. The pose is set to the path's pose at the step's start time t (not t + dt, Bullet's
// usual idiom): the body is then tested for contact at the same time as the free bodies; with
// the end-of-step pose, a ribbon meeting a bar's receding side touched it up to 3.6 steps late.
#pragma once

#include <functional>

#include <Eigen/Geometry>

#include "engine/body.hpp"

namespace rm {

class PrescribedMotion {
 public:
  using Path = std::function<Eigen::Isometry3d(double t)>;  // pose at time t (s), SI
  PrescribedMotion(Body* body, Path path);

  // Puts the body at path(t), moving as it did over [t - dt, t]: for the first step, or after
  // the scene jumps over idle time.
  void place(double t, double dt);
  // Before the world's step from time t.
  void drive(double t);

  Body* body() const { return body_; }
  Eigen::Isometry3d pose(double t) const { return path_(t); }

 private:
  Body* body_;
  Path path_;
};

}  // namespace rm
