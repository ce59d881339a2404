// A body's state in SI and Eigen, for code above the engine that must not touch Bullet (the
// renderer's snapshots, outputs).
#pragma once

#include <Eigen/Geometry>

#include "engine/body.hpp"

namespace rm {

struct BodyState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();      // centre-of-mass frame in the world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s, of the centre of mass
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s

  // Position and velocity of a point fixed in the body, given in its centre-of-mass frame.
  Eigen::Vector3d pointAt(const Eigen::Vector3d& local) const { return pose * local; }
  Eigen::Vector3d velocityAt(const Eigen::Vector3d& local) const {
    return velocity + angular_velocity.cross(pose.linear() * local);  // v + omega x r
  }
};

BodyState bodyState(const Body* body);
// Sets a dynamic body's centre-of-mass and angular velocities.
void setBodyVelocity(Body* body, const Eigen::Vector3d& velocity,
                     const Eigen::Vector3d& angularVelocity = Eigen::Vector3d::Zero());

}  // namespace rm
