#include "engine/bullet/hertz_contacts.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/convert.hpp"
#include "engine/bullet/world.hpp"
#include "engine/parallel_for.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

constexpr double kInfinite = std::numeric_limits<double>::infinity();

// m: the radius of curvature of a body's surface at a contact, for Hertz's R*. Spheres and
// capsules (a sphere meeting a capsule's cylinder sees its radius across the axis and an
// infinite one along it; the smaller, as the bar contacts take it) have their radius; boxes,
// the trough and other walls are flat or concave to a sphere of ours: infinite.
double curvatureRadius(const btCollisionShape* shape, int part) {
  switch (shape->getShapeType()) {
    case SPHERE_SHAPE_PROXYTYPE:
      return static_cast<const btSphereShape*>(shape)->getRadius();
    case CAPSULE_SHAPE_PROXYTYPE:
      return static_cast<const btCapsuleShape*>(shape)->getRadius();
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto* compound = static_cast<const btCompoundShape*>(shape);
      if (part < 0 || part >= compound->getNumChildShapes()) return kInfinite;
      return curvatureRadius(compound->getChildShape(part), -1);
    }
    default:
      return kInfinite;
  }
}

double inverse(double r) {
  return std::isfinite(r) ? 1.0 / r : 0.0;
}

bool dynamicBody(const btCollisionObject* o) {
  return !o->isStaticOrKinematicObject() && btRigidBody::upcast(o) != nullptr;
}

}  // namespace

bool HertzContacts::Key::operator==(const Key& o) const {
  return a == o.a && b == o.b && std::memcmp(parts, o.parts, sizeof(parts)) == 0;
}

std::size_t HertzContacts::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = reinterpret_cast<std::uintptr_t>(k.a) * 0x9E3779B97F4A7C15ull;
  h ^= reinterpret_cast<std::uintptr_t>(k.b) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
  for (const std::int32_t p : k.parts) {
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(p)) + 0x9E3779B9ull + (h << 6) +
         (h >> 2);
  }
  return static_cast<std::size_t>(h);
}

HertzContacts::HertzContacts(const InteractionSpec& pairs) : laws_(InteractionSpec::kPairCount) {
  for (int i = 0; i < kMaterialCount; ++i) {
    for (int j = i; j < kMaterialCount; ++j) {
      const auto a = static_cast<Material>(i), b = static_cast<Material>(j);
      laws_[InteractionSpec::slot(a, b)] = HertzMindlinLaw::between(a, b, pairs);
    }
  }
}

void HertzContacts::compute(const Point& p, double dt, Result& out) const {
  const btManifoldPoint& pt = p.manifold->getContactPoint(p.index);
  const btCollisionObject* oa = p.manifold->getBody0();
  const btCollisionObject* ob = p.manifold->getBody1();
  const btRigidBody* a = btRigidBody::upcast(oa);
  const btRigidBody* b = btRigidBody::upcast(ob);
  const BodyInfo& ia = bodyInfo(oa);
  const BodyInfo& ib = bodyInfo(ob);
  const HertzMindlinLaw& law = laws_[InteractionSpec::slot(ia.material, ib.material)];

  ContactPoint c;
  c.normal = toEigen(pt.m_normalWorldOnB);
  c.overlap = -pt.getDistance();
  const double ka = inverse(curvatureRadius(oa->getCollisionShape(), pt.m_index0));
  const double kb = inverse(curvatureRadius(ob->getCollisionShape(), pt.m_index1));
  c.r_star = 1.0 / (ka + kb);  // two flat surfaces never meet here (steel is never dynamic)
  const double wa = a != nullptr ? a->getInvMass() : 0.0;
  const double wb = b != nullptr ? b->getInvMass() : 0.0;
  c.m_star = 1.0 / (wa + wb);
  const Eigen::Vector3d at =
      0.5 * (toEigen(pt.m_positionWorldOnA) + toEigen(pt.m_positionWorldOnB));
  const Eigen::Vector3d xa = toEigen(oa->getWorldTransform().getOrigin());
  const Eigen::Vector3d xb = toEigen(ob->getWorldTransform().getOrigin());
  Eigen::Vector3d va = Eigen::Vector3d::Zero(), vb = Eigen::Vector3d::Zero();
  Eigen::Vector3d wA = Eigen::Vector3d::Zero(), wB = Eigen::Vector3d::Zero();
  if (a != nullptr) {
    wA = toEigen(a->getAngularVelocity());
    va = toEigen(a->getLinearVelocity()) + wA.cross(at - xa);
  }
  if (b != nullptr) {
    wB = toEigen(b->getAngularVelocity());
    vb = toEigen(b->getLinearVelocity()) + wB.cross(at - xb);
  }
  c.velocity = va - vb;
  c.angular_velocity = wA - wB;
  c.backing = seriesBacking(ia.backing_stiffness, ib.backing_stiffness);

  ContactHistory h;
  if (const auto it = springs_.find(p.key); it != springs_.end()) {
    h = it->second;
    if (p.flip) h.xi = -h.xi;
  }
  const ContactForce f = hertzMindlin(law, c, h, dt);
  const Eigen::Vector3d& xi = h.xi;
  out.force = f.force;
  out.tangential = f.tangential;
  out.at = at;
  out.normal = f.normal;
  out.history = h;
  // Rolling: each body with a rolling radius takes R_i times the law's torque per radius, R_i
  // the distance from its centre to the contact point.
  out.torque_a = ia.rolling_radius > 0 ? Eigen::Vector3d(-(at - xa).norm() * f.rolling_per_radius)
                                       : Eigen::Vector3d::Zero();
  out.torque_b = ib.rolling_radius > 0 ? Eigen::Vector3d((at - xb).norm() * f.rolling_per_radius)
                                       : Eigen::Vector3d::Zero();
  out.energy = contactEnergy(law, c, f, xi);
}

void HertzContacts::apply(btDispatcher& dispatcher, double dt, int threads) {
  // 1. The points in contact, in the manifolds' order (serial: it fixes the order of the sums).
  points_.clear();
  const int manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    btPersistentManifold* man = dispatcher.getManifoldByIndexInternal(m);
    const void* b0 = man->getBody0();
    const void* b1 = man->getBody1();
    const bool flip = b1 < b0;
    const std::size_t first = points_.size();
    for (int i = 0; i < man->getNumContacts(); ++i) {
      btManifoldPoint& pt = man->getContactPoint(i);
      pt.m_appliedImpulse = 0;
      pt.m_appliedImpulseLateral1 = 0;
      pt.m_appliedImpulseLateral2 = 0;
      if (!(pt.getDistance() < 0)) continue;
      Point p{man, i, {flip ? b1 : b0, flip ? b0 : b1, {}}, flip};
      if (flip) {
        p.key.parts[0] = pt.m_partId1, p.key.parts[1] = pt.m_index1;
        p.key.parts[2] = pt.m_partId0, p.key.parts[3] = pt.m_index0;
      } else {
        p.key.parts[0] = pt.m_partId0, p.key.parts[1] = pt.m_index0;
        p.key.parts[2] = pt.m_partId1, p.key.parts[3] = pt.m_index1;
      }
      // One contact per pair of parts: a sphere meets a convex part (a sphere, a box, a
      // capsule, a compound's child) or the trough at one point, but a persistent manifold
      // can hold a second, older point of the same contact for a step or two (until Bullet's
      // refresh drops it). Rigid contacts share the load among such points; a penalty force
      // would count it twice. The deepest point is the contact.
      bool merged = false;
      for (std::size_t k = first; k < points_.size(); ++k) {
        if (!(points_[k].key == p.key)) continue;
        merged = true;
        if (pt.getDistance() < man->getContactPoint(points_[k].index).getDistance()) {
          points_[k].index = i;
        }
      }
      if (!merged) points_.push_back(p);
    }
  }

  // 2. Their forces, in parallel: each reads the bodies and last step's springs, writes its slot.
  const int n = static_cast<int>(points_.size());
  results_.resize(points_.size());
  // Below a few hundred points a thread team costs more than it saves.
  parallelFor(n, threads, 256, [&](int i) { compute(points_[i], dt, results_[i]); });

  // 3. Forces onto the bodies, impulses into the points, springs kept: serial, in order.
  next_.clear();
  stored_ = 0;
  for (int i = 0; i < n; ++i) {
    const Point& p = points_[i];
    const Result& r = results_[i];
    btManifoldPoint& pt = p.manifold->getContactPoint(p.index);
    const double ft = r.tangential.norm();
    pt.m_appliedImpulse = r.normal * dt;
    if (ft > 0) {
      pt.m_lateralFrictionDir1 = toBullet(r.tangential / ft);
      pt.m_appliedImpulseLateral1 = ft * dt;
    }
    auto* oa = const_cast<btCollisionObject*>(p.manifold->getBody0());
    auto* ob = const_cast<btCollisionObject*>(p.manifold->getBody1());
    if (dynamicBody(oa)) {
      btRigidBody* a = btRigidBody::upcast(oa);
      const Eigen::Vector3d arm = r.at - toEigen(a->getWorldTransform().getOrigin());
      a->applyCentralForce(toBullet(r.force));
      a->applyTorque(toBullet(arm.cross(r.force) + r.torque_a));
    }
    if (dynamicBody(ob)) {
      btRigidBody* b = btRigidBody::upcast(ob);
      const Eigen::Vector3d arm = r.at - toEigen(b->getWorldTransform().getOrigin());
      b->applyCentralForce(toBullet(-r.force));
      b->applyTorque(toBullet(-arm.cross(r.force) + r.torque_b));
    }
    ContactHistory& kept = next_[p.key];
    kept = r.history;
    if (p.flip) kept.xi = -kept.xi;
    stored_ += r.energy;
  }
  springs_.swap(next_);
}

}  // namespace rm
