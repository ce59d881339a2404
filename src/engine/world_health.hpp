// The one health check of every scene and of the tests' fixture: a run is unstable when a
// free body's state is not finite (the time step was too large for a stiffness) or its centre
// has left the region where it can be (it escaped through a wall).
#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "engine/body_tag.hpp"

namespace rm {

class PhysicsWorld;

struct BodyFault {
  BodyTag tag = kUntagged;
  int index = -1;      // the body's BodyInfo::index
  bool finite = true;  // false: a non-finite position or velocity; true: it left the box
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, centre of mass
};

// The first dynamic body (in the world's order) whose position, velocity or angular velocity
// is not finite, or whose centre of mass lies outside `box`; nothing if all are healthy.
std::optional<BodyFault> findUnhealthyBody(const PhysicsWorld& world,
                                           const Eigen::AlignedBox3d& box);

}  // namespace rm
