// Conversions between Bullet's and Eigen's vectors, matrices and poses, for the engine's own
// files (the one place that sees both types; nothing above the engine includes this). Vectors
// overload toEigen/toBullet; bases and poses have their own names, so that Eigen expressions
// (a matrix column, say) convert as vectors without ambiguity.
#pragma once

#include <LinearMath/btTransform.h>
#include <Eigen/Geometry>

namespace rm {

inline Eigen::Vector3d toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
inline btVector3 toBullet(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
inline Eigen::Matrix3d toEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  }
  return r;
}
inline btMatrix3x3 toBulletBasis(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}
inline Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = toEigen(t.getBasis());
  p.translation() = toEigen(t.getOrigin());
  return p;
}
inline btTransform toBulletTransform(const Eigen::Isometry3d& p) {
  return btTransform(toBulletBasis(Eigen::Matrix3d(p.linear())),
                     toBullet(Eigen::Vector3d(p.translation())));
}

}  // namespace rm
