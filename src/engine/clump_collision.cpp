#include "engine/bullet/clump_collision.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <btBulletDynamicsCommon.h>

#include "engine/bullet/trough_shape.hpp"

namespace rm {
namespace {

using SphereGap = SurfaceGap;

bool troughGap(const btCollisionShape* shape, const btVector3& c, double r, SphereGap& out) {
  return troughSphereGap(*static_cast<const TroughShape*>(shape), c, r, out);
}

bool capsuleGap(const btCollisionShape* shape, const btVector3& c, double r, SphereGap& out) {
  const auto* capsule = static_cast<const btCapsuleShape*>(shape);
  const int axis = capsule->getUpAxis();
  const double h = capsule->getHalfHeight();
  btVector3 q(0, 0, 0);
  q[axis] = std::clamp<double>(c[axis], -h, h);
  const btVector3 d = c - q;
  const double dist = d.length();
  if (dist < 1e-12) return false;
  out.normal = d / dist;
  out.point = q + out.normal * capsule->getRadius();
  out.gap = dist - capsule->getRadius() - r;
  return true;
}

using GapFunction = bool (*)(const btCollisionShape*, const btVector3&, double, SphereGap&);

bool allSpheres(const btCompoundShape* compound) {
  for (int i = 0; i < compound->getNumChildShapes(); ++i) {
    if (compound->getChildShape(i)->getShapeType() != SPHERE_SHAPE_PROXYTYPE) return false;
  }
  return compound->getNumChildShapes() > 0;
}

class ClumpAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  ClumpAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                 const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                 bool swapped, GapFunction gapOf)
      : btActivatingCollisionAlgorithm(ci, body0, body1), swapped_(swapped), gapOf_(gapOf) {
    const btCollisionObjectWrapper* clump = swapped ? body1 : body0;
    const btCollisionObjectWrapper* other = swapped ? body0 : body1;
    const auto* compound = static_cast<const btCompoundShape*>(clump->getCollisionShape());
    const int n = compound->getNumChildShapes();
    centres_.reserve(n);
    radii_.reserve(n);
    btVector3 lo(1e30, 1e30, 1e30), hi(-1e30, -1e30, -1e30);
    for (int i = 0; i < n; ++i) {
      centres_.push_back(compound->getChildTransform(i).getOrigin());
      radii_.push_back(static_cast<const btSphereShape*>(compound->getChildShape(i))->getRadius());
      lo.setMin(centres_.back());
      hi.setMax(centres_.back());
    }
    boundCentre_ = 0.5 * (lo + hi);
    boundRadius_ = 0;
    for (int i = 0; i < n; ++i) {
      boundRadius_ = std::max(boundRadius_, (centres_[i] - boundCentre_).length() + radii_[i]);
    }
    manifolds_.assign(n, nullptr);
    // The same contact breaking distance Bullet's dispatcher would give the pair's manifolds.
    threshold_ = std::min(
        clump->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold),
        other->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold));
  }

  ~ClumpAlgorithm() override {
    for (auto* m : manifolds_) {
      if (m != nullptr) m_dispatcher->releaseManifold(m);
    }
  }

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo&,
                        btManifoldResult* result) override {
    const btCollisionObjectWrapper* clump = swapped_ ? body1 : body0;
    const btCollisionObjectWrapper* other = swapped_ ? body0 : body1;
    const btTransform& otherWorld = other->getWorldTransform();
    const btTransform otherFromClump = otherWorld.inverseTimes(clump->getWorldTransform());
    const btCollisionShape* shape = other->getCollisionShape();
    SphereGap g;
    // Nothing can touch if the clump's bounding sphere does not (and no contact is pending).
    if (live_ == 0 && gapOf_(shape, otherFromClump * boundCentre_, boundRadius_, g) &&
        g.gap > threshold_) {
      return;
    }
    for (std::size_t i = 0; i < centres_.size(); ++i) {
      const bool near =
          gapOf_(shape, otherFromClump * centres_[i], radii_[i], g) && g.gap < threshold_;
      btPersistentManifold*& m = manifolds_[i];
      if (!near && m == nullptr) continue;
      if (m == nullptr) {
        // Manifold order (clump, other): points and normals are reported on the other body.
        m = m_dispatcher->getNewManifold(clump->getCollisionObject(), other->getCollisionObject());
        ++live_;
      }
      result->setPersistentManifold(m);
      if (swapped_) {
        result->setShapeIdentifiersB(-1, static_cast<int>(i));
      } else {
        result->setShapeIdentifiersA(-1, static_cast<int>(i));
      }
      if (near)
        result->addContactPoint(otherWorld.getBasis() * g.normal, otherWorld * g.point, g.gap);
      result->refreshContactPoints();
      if (m->getNumContacts() == 0) {
        m_dispatcher->releaseManifold(m);
        m = nullptr;
        --live_;
      }
    }
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    for (auto* m : manifolds_) {
      if (m != nullptr) manifolds.push_back(m);
    }
  }

 private:
  bool swapped_;  // true: body0 is the other shape, body1 the clump
  GapFunction gapOf_;
  std::vector<btVector3> centres_;  // children, clump body frame
  std::vector<double> radii_;
  btVector3 boundCentre_;
  double boundRadius_ = 0;
  double threshold_ = 0;
  std::vector<btPersistentManifold*> manifolds_;  // per child, while it has a contact
  int live_ = 0;                                  // non-null manifolds
};

struct ClumpCreateFunc : public btCollisionAlgorithmCreateFunc {
  GapFunction gapOf = nullptr;
  btCollisionAlgorithmCreateFunc* fallback = nullptr;  // Bullet's compound algorithm

  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override {
    const btCollisionObjectWrapper* clump = m_swapped ? body1 : body0;
    if (!allSpheres(static_cast<const btCompoundShape*>(clump->getCollisionShape()))) {
      return fallback->CreateCollisionAlgorithm(ci, body0, body1);
    }
    void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(ClumpAlgorithm));
    return new (mem) ClumpAlgorithm(ci, body0, body1, m_swapped, gapOf);
  }
};

}  // namespace

void registerClumpAlgorithms(btCollisionDispatcher& dispatcher,
                             btCollisionConfiguration& configuration) {
  struct Entry {
    int other;
    GapFunction gap;
  };
  static ClumpCreateFunc funcs[2][2];  // [shape][swapped]
  const Entry entries[2] = {{CUSTOM_CONCAVE_SHAPE_TYPE, &troughGap},
                            {CAPSULE_SHAPE_PROXYTYPE, &capsuleGap}};
  for (int e = 0; e < 2; ++e) {
    ClumpCreateFunc& direct = funcs[e][0];
    ClumpCreateFunc& swapped = funcs[e][1];
    direct.gapOf = swapped.gapOf = entries[e].gap;
    direct.fallback =
        configuration.getCollisionAlgorithmCreateFunc(COMPOUND_SHAPE_PROXYTYPE, entries[e].other);
    swapped.fallback =
        configuration.getCollisionAlgorithmCreateFunc(entries[e].other, COMPOUND_SHAPE_PROXYTYPE);
    swapped.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, entries[e].other, &direct);
    dispatcher.registerCollisionCreateFunc(entries[e].other, COMPOUND_SHAPE_PROXYTYPE, &swapped);
  }
}

}  // namespace rm
