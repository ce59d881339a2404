// The mill trough as an exact half cylinder for Bullet: a custom concave shape and the
// sphere-trough collision algorithm that goes with it.
//
// A triangle mesh of the trough (even of 360 facets) made every sphere of every ribbon query
// a BVH and run the triangle callbacks each step; a sphere's contact with the inside of a
// cylinder is a closed form instead: gap = R - |(y, z)| - r below the axis plane. This is
// exact (no facets) and much cheaper. Spheres are the only shapes that meet the trough (clump
// children and bonded spheres alike).
#pragma once

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/CollisionShapes/btConcaveShape.h>

class btCollisionDispatcher;

namespace rm {

// The inside of the half cylinder of radius R about the x axis, z <= 0, for |x| <= L/2, in the
// body's frame. Material lies outside radius R.
class TroughShape : public btConcaveShape {
 public:
  TroughShape(double radius, double length);
  double radius() const { return radius_; }
  double length() const { return length_; }

  void getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const override;
  // No triangles: contacts come from SphereTroughAlgorithm; rays and convex casts ignore it.
  void processAllTriangles(btTriangleCallback*, const btVector3&, const btVector3&) const override {
  }
  void setLocalScaling(const btVector3& scaling) override { scaling_ = scaling; }
  const btVector3& getLocalScaling() const override { return scaling_; }
  void calculateLocalInertia(btScalar, btVector3& inertia) const override { inertia.setZero(); }
  const char* getName() const override { return "RibbonmillTrough"; }

 private:
  double radius_;
  double length_;
  btVector3 scaling_{1, 1, 1};
};

// Gap between a sphere (centre c in the trough's frame, radius r) and the trough, with the
// trough's surface point and its normal into the mill (trough frame). False when the sphere
// centre is not below the axis plane within the trough's length (no trough there).
struct SurfaceGap {
  double gap = 0;             // m, signed: negative is overlap
  btVector3 normal{0, 0, 1};  // on the other surface, pointing towards the sphere
  btVector3 point{0, 0, 0};   // on the other surface
};
bool troughSphereGap(const TroughShape& trough, const btVector3& c, double r, SurfaceGap& out);

class SphereTroughAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  SphereTroughAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                        const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, bool swapped);
  ~SphereTroughAlgorithm() override;
  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                        btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (manifold_ != nullptr) manifolds.push_back(manifold_);
  }

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  btPersistentManifold* manifold_ = nullptr;
  bool swapped_;  // true: body0 is the trough
};

// Routes sphere-trough pairs (both orders, contacts and closest points) to the algorithm.
void registerTroughAlgorithms(btCollisionDispatcher& dispatcher);

}  // namespace rm
