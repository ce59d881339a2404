// A body held on a spring and a damper along one world axis: a surface that gives under load,
// such as the mill's sieve mesh, which the paper describes as pushed away from the bars by the
// feed's weight and by the ribbons nipped between bar and mesh (its section 2).
//
// The body is a dynamic body of the world, free to move only along the axis (Bullet's linear
// factor) and not to rotate; gravity does not act on it (the spring's rest length holds its
// weight). Before each step the mount applies F = -(k u + c du/dt) along the axis, u being
// the body's displacement from where it was mounted, and the world integrates it with every
// other body, its contacts included, so a contact pressing it in widens the gap it bounds.
#pragma once

#include <Eigen/Dense>

#include "engine/body.hpp"

namespace rm {

class PhysicsWorld;

struct SpringMountSpec {
  int axis = 2;              // -, world axis the body moves along: 0 x, 1 y, 2 z
  double stiffness = 0;      // N/m, > 0
  double damping_ratio = 0;  // -, [0, 2]: of the critical damping 2 sqrt(k m) for the body's mass
};

class SpringMount {
 public:
  // Throws std::invalid_argument for a static or kinematic body, an axis outside 0-2, a
  // stiffness that is not positive or a damping ratio outside [0, 2].
  SpringMount(PhysicsWorld& world, Body* body, const SpringMountSpec& spec);
  ~SpringMount();
  SpringMount(const SpringMount&) = delete;
  SpringMount& operator=(const SpringMount&) = delete;

  double displacement() const;             // m, along the axis from the mounted position
  double force() const { return force_; }  // N, the spring and damper's, applied this step
  // J, the spring's elastic energy now: k u^2 / 2 (for an energy audit).
  double storedEnergy() const;
  // s, the period of the mounted body on its spring alone: 2 pi sqrt(m / k).
  double period() const;

 private:
  PhysicsWorld& world_;
  Body* body_;
  SpringMountSpec spec_;
  double rest_ = 0;     // m, the body's coordinate along the axis when mounted
  double damping_ = 0;  // N s/m
  double force_ = 0;    // N
  int hook_ = -1;
};

}  // namespace rm
