// The Bullet adapter's contact coefficients (physics_world.cpp's combined-coefficient callbacks):
// every contact point Bullet's narrowphase makes carries the pair table's restitution, friction
// and rolling friction, read here from Bullet's own manifolds.
#include <numbers>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"
#include "sphere_floor_rig.hpp"

namespace rm {
namespace {

using namespace rm::test;  // kRadius, kMass, kInertia, the tags
using Rig = SphereFloorRig;

// The pair table, not Bullet's product rule, sets every contact's coefficients.
TEST(ContactLaws, CoefficientsArePerMaterialPair) {
  Rig rig(1e-5);
  rig.addSteelFloor();
  rig.addSphere(Eigen::Vector3d(0, 0, kRadius - 1e-5), Eigen::Vector3d(0, 0, 0), 0);
  rig.addSphere(Eigen::Vector3d(2 * kRadius - 1e-5, 0, kRadius - 1e-5), Eigen::Vector3d(0, 0, 0),
                1);
  rig.world.step();
  int steel = 0, ribbon = 0;
  auto* d = bulletWorld(rig.world).getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    const bool rr = bodyInfo(pm->getBody0()).material == Material::Ribbon &&
                    bodyInfo(pm->getBody1()).material == Material::Ribbon;
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      const btManifoldPoint& cp = pm->getContactPoint(c);
      EXPECT_DOUBLE_EQ(cp.m_combinedRestitution, rr ? 0.3 : 0.4);
      EXPECT_DOUBLE_EQ(cp.m_combinedFriction, 0.5);
      EXPECT_DOUBLE_EQ(cp.m_combinedRollingFriction, 0.01 * kRadius);
      (rr ? ribbon : steel)++;
    }
  }
  EXPECT_GE(steel, 2);
  EXPECT_GE(ribbon, 1);
}

}  // namespace
}  // namespace rm
