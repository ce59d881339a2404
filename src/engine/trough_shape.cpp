#include "engine/bullet/trough_shape.hpp"

#include <cmath>

#include <btBulletDynamicsCommon.h>

namespace rm {

TroughShape::TroughShape(double radius, double length) : radius_(radius), length_(length) {
  m_shapeType = CUSTOM_CONCAVE_SHAPE_TYPE;
}

void TroughShape::getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const {
  const btVector3 lo(-0.5 * length_, -radius_, -radius_), hi(0.5 * length_, radius_, 0.0);
  btTransformAabb(lo, hi, 0.0, t, aabbMin, aabbMax);
}

bool troughSphereGap(const TroughShape& trough, const btVector3& c, double r, SurfaceGap& out) {
  const double rho = std::sqrt(c.y() * c.y() + c.z() * c.z());
  if (!(c.z() < 0.0) || std::abs(c.x()) > 0.5 * trough.length() || rho < 1e-12) return false;
  const double R = trough.radius();
  out.gap = R - rho - r;
  out.normal = btVector3(0.0, -c.y() / rho, -c.z() / rho);
  out.point = btVector3(c.x(), c.y() * R / rho, c.z() * R / rho);
  return true;
}

SphereTroughAlgorithm::SphereTroughAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                             const btCollisionObjectWrapper* body0,
                                             const btCollisionObjectWrapper* body1, bool swapped)
    : btActivatingCollisionAlgorithm(ci, body0, body1), swapped_(swapped) {
  const btCollisionObjectWrapper* sphere = swapped ? body1 : body0;
  const btCollisionObjectWrapper* trough = swapped ? body0 : body1;
  // Manifold order (sphere, trough): reported normals and points are the trough's (body B).
  manifold_ =
      m_dispatcher->getNewManifold(sphere->getCollisionObject(), trough->getCollisionObject());
}

SphereTroughAlgorithm::~SphereTroughAlgorithm() {
  if (manifold_ != nullptr) m_dispatcher->releaseManifold(manifold_);
}

void SphereTroughAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                             const btCollisionObjectWrapper* body1,
                                             const btDispatcherInfo&, btManifoldResult* result) {
  const btCollisionObjectWrapper* sphereWrap = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* troughWrap = swapped_ ? body0 : body1;
  const auto* sphere = static_cast<const btSphereShape*>(sphereWrap->getCollisionShape());
  const auto* trough = static_cast<const TroughShape*>(troughWrap->getCollisionShape());
  const btTransform& T = troughWrap->getWorldTransform();
  const btVector3 c = T.invXform(sphereWrap->getWorldTransform().getOrigin());
  result->setPersistentManifold(manifold_);
  SurfaceGap g;
  if (troughSphereGap(*trough, c, sphere->getRadius(), g) &&
      g.gap < manifold_->getContactBreakingThreshold()) {
    result->addContactPoint(T.getBasis() * g.normal, T * g.point, g.gap);
  }
  result->refreshContactPoints();
}

btCollisionAlgorithm* SphereTroughAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SphereTroughAlgorithm));
  return new (mem) SphereTroughAlgorithm(ci, body0, body1, m_swapped);
}

void registerTroughAlgorithms(btCollisionDispatcher& dispatcher) {
  static SphereTroughAlgorithm::CreateFunc sphereFirst;
  static SphereTroughAlgorithm::CreateFunc troughFirst;
  troughFirst.m_swapped = true;
  dispatcher.registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, CUSTOM_CONCAVE_SHAPE_TYPE,
                                         &sphereFirst);
  dispatcher.registerCollisionCreateFunc(CUSTOM_CONCAVE_SHAPE_TYPE, SPHERE_SHAPE_PROXYTYPE,
                                         &troughFirst);
  dispatcher.registerClosestPointsCreateFunc(SPHERE_SHAPE_PROXYTYPE, CUSTOM_CONCAVE_SHAPE_TYPE,
                                             &sphereFirst);
  dispatcher.registerClosestPointsCreateFunc(CUSTOM_CONCAVE_SHAPE_TYPE, SPHERE_SHAPE_PROXYTYPE,
                                             &troughFirst);
}

}  // namespace rm
