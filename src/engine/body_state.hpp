// A body's state in SI and Eigen, for code above the engine that must not touch Bullet (the
// renderer's snapshots, outputs, the tests), and the few ways to set it from outside the world.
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
// Moves a dynamic body's centre-of-mass frame to `pose` at once (a jump, not a motion: its
// velocities are kept); the rotation is taken as the pose's quaternion, as PhysicsWorld's
// addDynamic takes it.
void setBodyPose(Body* body, const Eigen::Isometry3d& pose);
// Adds a force (N, world frame, at the centre of mass) or a torque (N m, world frame) to a
// dynamic body for the next step: it acts in that step as a pre-step hook's does
// (PhysicsWorld::addPreStepHook) and is cleared after it.
void applyBodyForce(Body* body, const Eigen::Vector3d& force);
void applyBodyTorque(Body* body, const Eigen::Vector3d& torque);

}  // namespace rm
