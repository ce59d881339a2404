// Test fixture helper: fail on NaN or escaped bodies, through the engine's own health check.
#pragma once

#include <gtest/gtest.h>

#include "engine/physics_world.hpp"
#include "engine/world_health.hpp"

namespace rm::testing {

// Every dynamic body of the world has a finite state and lies inside the box [lo, hi].
inline ::testing::AssertionResult worldHealthy(const PhysicsWorld& world, const Eigen::Vector3d& lo,
                                               const Eigen::Vector3d& hi) {
  const Eigen::AlignedBox3d box(lo, hi);
  const auto fault = findUnhealthyBody(world, box);
  if (!fault) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "body (tag " << fault->tag << ", index " << fault->index << ") "
         << (fault->finite ? "escaped" : "has a non-finite state") << " at (" << fault->position.x()
         << ", " << fault->position.y() << ", " << fault->position.z() << ") m";
}

}  // namespace rm::testing
