// A clumped ribbon's mass properties against the analytic sums of its sphere grid, and its
// compound shape (engine/clump.hpp's ClumpTemplate, a btCompoundShape) against Bullet's own
// principal-axis computation (which is exact when given per-child masses).
#include <algorithm>
#include <numbers>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "engine/bullet/world.hpp"
#include "engine/clump.hpp"

namespace rm {
namespace {

// Closed form for an nw x nl single-layer square grid of spheres of radius r, spacing d = 2r,
// centred on the origin: about the centre, the x (width) axis inertia sums m (z^2 + y^2) etc.
struct GridInertia {
  double mass, ixx, iyy, izz;
};
GridInertia analyticGrid(int nw, int nl, double r, double rho) {
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double d = 2 * r;
  const int n = nw * nl;
  // sum over a centred row of n points at spacing d of x^2 = d^2 n (n^2 - 1) / 12
  const double sx2 = nl * d * d * nw * (nw * nw - 1) / 12.0;
  const double sz2 = nw * d * d * nl * (nl * nl - 1) / 12.0;
  const double own = n * 0.4 * m * r * r;
  return {n * m, own + m * sz2, own + m * (sx2 + sz2), own + m * sx2};
}

class ClumpGrid : public ::testing::TestWithParam<int> {};

TEST_P(ClumpGrid, MassCentreAndInertiaMatchAnalyticSums) {
  RibbonSpec spec{0.9e-3, 0, 25.2e-3, 4000.0};  // the clumped ribbon: 14 spheres across
  spec.length = GetParam() * spec.sphereDiameter();
  const double r = spec.sphere_radius;
  const auto c = spec.centres();
  const MassProperties p =
      sphereUnionMassProperties(c, std::vector<double>(c.size(), r), spec.density);
  const GridInertia a = analyticGrid(spec.spheresWide(), spec.spheresLong(), r, spec.density);
  EXPECT_NEAR(p.mass, a.mass, 1e-14 * a.mass);
  EXPECT_LT(p.centre.norm(), 1e-15);
  EXPECT_NEAR(p.inertia(0, 0), a.ixx, 1e-12 * a.iyy);
  EXPECT_NEAR(p.inertia(1, 1), a.iyy, 1e-12 * a.iyy);
  EXPECT_NEAR(p.inertia(2, 2), a.izz, 1e-12 * a.iyy);
  EXPECT_NEAR(p.inertia(0, 1), 0.0, 1e-12 * a.iyy);
  EXPECT_NEAR(p.inertia(0, 2), 0.0, 1e-12 * a.iyy);
  EXPECT_NEAR(p.inertia(1, 2), 0.0, 1e-12 * a.iyy);
  // Ascending principal moments are the sorted diagonal.
  std::vector<double> diag = {a.ixx, a.iyy, a.izz};
  std::sort(diag.begin(), diag.end());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.principal_moments[k], diag[k], 1e-12 * a.iyy);

  // Bullet's exact computation with per-child masses agrees; the template's body-frame
  // centres reproduce the same tensor.
  ClumpTemplate t(spec);
  std::vector<btScalar> masses(c.size(), a.mass / c.size());
  btTransform principal;
  btVector3 inertia;
  static_cast<btCompoundShape*>(bulletShape(t.shape()))
      ->calculatePrincipalAxisTransform(masses.data(), principal, inertia);
  std::vector<double> bullet = {inertia.x(), inertia.y(), inertia.z()};
  std::sort(bullet.begin(), bullet.end());
  // (Bullet takes each child's own inertia from the child shape: exact 2/5 m r^2 for spheres.)
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(bullet[k], diag[k], 1e-9 * a.iyy);
  EXPECT_LT(principal.getOrigin().length(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(RibbonLengths, ClumpGrid, ::testing::Values(28, 56));

}  // namespace
}  // namespace rm
