#include "engine/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rm {

HertzMindlinLaw HertzMindlinLaw::between(const MaterialSpec& a, const MaterialSpec& b,
                                         const ContactPairSpec& pair) {
  HertzMindlinLaw l;
  l.e_star = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngsModulus() +
                    (1 - b.poisson_ratio * b.poisson_ratio) / b.youngsModulus());
  l.g_star =
      1.0 / ((2 - a.poisson_ratio) / a.shear_modulus + (2 - b.poisson_ratio) / b.shear_modulus);
  // e = 0 would make beta 1 and the log infinite; 1e-6 is as dead a stop as any.
  const double e = std::clamp(pair.restitution, 1e-6, 1.0);
  const double lne = std::log(e);
  l.beta = -lne / std::sqrt(lne * lne + std::numbers::pi * std::numbers::pi);  // >= 0
  l.friction = pair.sliding_friction;
  l.rolling = pair.rolling_friction;
  return l;
}

HertzMindlinLaw HertzMindlinLaw::between(Material a, Material b, const InteractionSpec& pairs) {
  return between(materialProperties(a), materialProperties(b), pairs.pair(a, b));
}

ContactForce hertzMindlin(const HertzMindlinLaw& law, const ContactPoint& c, Eigen::Vector3d& xi,
                          double dt) {
  ContactForce out;
  if (!(c.overlap > 0)) {
    xi.setZero();
    return out;
  }
  static const double kDamp = 2.0 * std::sqrt(5.0 / 6.0);
  const Eigen::Vector3d& n = c.normal;
  const bool backed = c.backing > 0;
  // m: the Hertz contact's share of the overlap (all of it on a rigid backing).
  const double dh = backed ? hertzShareOfOverlap(4.0 / 3.0 * law.e_star * std::sqrt(c.r_star),
                                                 c.backing, c.overlap)
                           : c.overlap;
  const double root = std::sqrt(c.r_star * dh);
  const double sn = 2.0 * law.e_star * root;  // N/m, normal contact stiffness
  const double st = 8.0 * law.g_star * root;  // N/m, tangential contact stiffness
  // N/m: what the damping sees, the contact and its backing in series.
  const double s = backed ? sn * c.backing / (sn + c.backing) : sn;
  const double vn = c.velocity.dot(n);  // > 0: separating
  const Eigen::Vector3d vt = c.velocity - vn * n;

  const double elastic = 2.0 / 3.0 * sn * dh;  // N, = 4/3 E* sqrt(R*) d_h^1.5 = k_b d_b
  double fn = elastic - kDamp * law.beta * std::sqrt(s * c.m_star) * vn;
  if (law.limit_tension) fn = std::max(0.0, fn);
  const double press = std::max(0.0, fn);  // what friction and rolling see

  // Tangential spring: earlier slip turned into today's tangent plane (keeping its length),
  // plus this step's.
  const double len = xi.norm();
  xi -= xi.dot(n) * n;
  const double proj = xi.norm();
  if (proj > 0) xi *= len / proj;
  xi += vt * dt;
  Eigen::Vector3d ft = -st * xi - kDamp * law.beta * std::sqrt(st * c.m_star) * vt;
  const double limit = law.friction * press;
  const double ftn = ft.norm();
  if (ftn > limit) {
    ft = ftn > 0 ? Eigen::Vector3d(ft * (limit / ftn)) : Eigen::Vector3d::Zero();
    // Sliding: the spring holds what friction allows, so that reversing the slip sticks at
    // once (the damping part of the force is not stored).
    xi = st > 0 ? Eigen::Vector3d(-ft / st) : Eigen::Vector3d::Zero();
    out.sliding = true;
  }
  out.normal = fn;
  out.hertz_overlap = dh;
  // From the force, not d - d_h: that difference loses its digits when the backing is stiff.
  out.backing_deflection = backed ? elastic / c.backing : 0.0;
  out.tangential = ft;
  out.force = fn * n + ft;
  // Rolling: a constant torque against the relative rotation. Below 1e-9 rad/s the direction
  // is not defined; the torque is then left out (a resting sphere takes none).
  const double w = c.angular_velocity.norm();
  if (law.rolling > 0 && w > 1e-9) {
    out.rolling_per_radius = law.rolling * press * c.angular_velocity / w;
  }
  return out;
}

double contactEnergy(const HertzMindlinLaw& law, const ContactPoint& c, const ContactForce& f,
                     const Eigen::Vector3d& xi) {
  if (!(c.overlap > 0)) return 0.0;
  const double dh = f.hertz_overlap;
  const double root = std::sqrt(c.r_star * dh);
  double energy =
      8.0 / 15.0 * law.e_star * root * dh * dh + 0.5 * 8.0 * law.g_star * root * xi.squaredNorm();
  // F^2 / (2 k_b) = k_b d_b^2 / 2.
  if (c.backing > 0) energy += 0.5 * c.backing * f.backing_deflection * f.backing_deflection;
  return energy;
}

double seriesBacking(double a, double b) {
  if (a > 0 && b > 0) return a * b / (a + b);
  return a > 0 ? a : (b > 0 ? b : 0.0);
}

double hertzShareOfOverlap(double c, double k, double d) {
  if (!(d > 0)) return 0.0;
  // With x = sqrt(d_h): f(x) = x^3 - a (d - x^2) = 0, a = k / c (m^0.5). f is increasing and
  // convex for x > 0, with f(0) < 0, so it has one positive root, and Newton's iteration
  // started above it (f > 0) falls onto it monotonically, never overshooting. Both sqrt(d)
  // (d_h cannot exceed d) and (a d)^(1/3) (the root of x^3 = a d, the backing taking none of
  // the overlap) lie above it; the smaller is within a factor 1.33 of the root at worst
  // (a ~ sqrt(d), where the two shares are comparable), from which 5-6 steps reach the
  // tolerance. Tolerance: a step below 1e-13 of x. Convergence is quadratic, so the error left
  // is then ~1e-26, under the double's rounding: d_h and F are exact to rounding, far below
  // the integrator's O((w dt)^2) ~ 1e-4. The iteration cap only guards against a stall at
  // the last bit.
  const double a = k / c;
  double x = std::min(std::sqrt(d), std::cbrt(a * d));
  for (int i = 0; i < 60; ++i) {
    const double f = x * x * x - a * (d - x * x);
    const double df = 3.0 * x * x + 2.0 * a * x;
    const double step = f / df;
    x -= step;
    if (!(std::abs(step) > 1e-13 * x)) break;
  }
  return x * x;
}

double rayleighTimeStep(double radius, const MaterialSpec& m) {
  return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace rm
