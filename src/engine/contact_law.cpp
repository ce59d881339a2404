#include "engine/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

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
  l.yield_pressure = pair.yield_pressure;
  return l;
}

HertzMindlinLaw HertzMindlinLaw::between(Material a, Material b, const InteractionSpec& pairs) {
  return between(materialProperties(a), materialProperties(b), pairs.pair(a, b));
}

YieldPoint yieldPoint(double eStar, double rStar, double yieldPressure) {
  YieldPoint y;
  if (!(yieldPressure > 0)) return y;
  // Hertz's largest pressure is p_0 = 2 E* a / (pi R*) with a = sqrt(R* d): p_0 = p_y at
  // a_y = pi R* p_y / (2 E*), d_y = a_y^2 / R*.
  const double a = std::numbers::pi * rStar * yieldPressure / (2.0 * eStar);
  y.overlap = a * a / rStar;
  y.force = 4.0 / 3.0 * eStar * std::sqrt(rStar) * y.overlap * std::sqrt(y.overlap);
  return y;
}

namespace {

// The normal elastic-plastic state of a contact at overlap d: the elastic curve it is on
// (radius R, overlap from the curve's origin) and, while yielding, its force; advances the
// history's d_m, F_m.
struct NormalState {
  double radius = 0;   // m, R of the curve F = 4/3 E* sqrt(R) d_e^1.5 (R* elastic, R_p after)
  double overlap = 0;  // m, d_e, the overlap from that curve's origin
  bool plastic = false;
  double force = 0;  // N, the plastic law's force while yielding (on a curve: the caller's)
};

// Thornton's unloading curve from (d_m, F_m) past the yield point: F = 4/3 E* sqrt(R_p)
// (d - d_p)^1.5 through (d_m, F_m), with the contact radius a_p^2 = (2 F_m + F_y) / (2 pi p_y).
struct UnloadingCurve {
  double radius = 0;  // m, R_p
  double dent = 0;    // m, d_p
};
UnloadingCurve unloadingCurve(const HertzMindlinLaw& law, const YieldPoint& y, double dm,
                              double fm) {
  UnloadingCurve u;
  const double ap2 = (2.0 * fm + y.force) / (2.0 * std::numbers::pi * law.yield_pressure);
  u.radius = 4.0 * law.e_star * ap2 * std::sqrt(ap2) / (3.0 * fm);
  u.dent = dm - std::cbrt(std::pow(3.0 * fm / (4.0 * law.e_star * std::sqrt(u.radius)), 2));
  return u;
}

NormalState plasticNormal(const HertzMindlinLaw& law, double rStar, double d, ContactHistory& h) {
  NormalState s;
  const YieldPoint y = yieldPoint(law.e_star, rStar, law.yield_pressure);
  if (d >= h.max_overlap) h.max_overlap = d;  // loading
  if (h.max_overlap <= y.overlap) {
    // Never past the yield point: Hertz's curve. (F_m is read only after a yield.)
    s.radius = rStar;
    s.overlap = d;
    return s;
  }
  if (d >= h.max_overlap) {
    // Loading past d_y: a force growing at the pressure p_y over the area pi R* d. The elastic
    // curve it would unload on from here holds its energy (the rest went into the plastic
    // flow); its contact radius is the loading one, a^2 = R* d.
    s.force = y.force + std::numbers::pi * law.yield_pressure * rStar * (d - y.overlap);
    s.plastic = true;
    h.max_force = s.force;
  }
  // Loading, unloading or reloading: the dented surface's elastic curve through (d_m, F_m).
  const UnloadingCurve u = unloadingCurve(law, y, h.max_overlap, h.max_force);
  s.radius = u.radius;
  s.overlap = std::max(0.0, d - u.dent);
  return s;
}

}  // namespace

ContactForce hertzMindlin(const HertzMindlinLaw& law, const ContactPoint& c, Eigen::Vector3d& xi,
                          double dt) {
  if (law.yield_pressure > 0) {
    throw std::logic_error(
        "hertzMindlin: a plastic law (yield_pressure > 0) needs the "
        "contact's ContactHistory, not only its spring");
  }
  ContactHistory h;
  h.xi = xi;
  const ContactForce f = hertzMindlin(law, c, h, dt);
  xi = h.xi;
  return f;
}

ContactForce hertzMindlin(const HertzMindlinLaw& law, const ContactPoint& c, ContactHistory& h,
                          double dt) {
  ContactForce out;
  Eigen::Vector3d& xi = h.xi;
  if (!(c.overlap > 0)) {
    h = ContactHistory();
    return out;
  }
  static const double kDamp = 2.0 * std::sqrt(5.0 / 6.0);
  const Eigen::Vector3d& n = c.normal;
  const bool backed = c.backing > 0;
  if (backed && law.yield_pressure > 0) {
    throw std::logic_error("hertzMindlin: a plastic contact on a backing is not modelled");
  }
  // m: the Hertz contact's share of the overlap (all of it on a rigid backing).
  const double dh = backed ? hertzShareOfOverlap(4.0 / 3.0 * law.e_star * std::sqrt(c.r_star),
                                                 c.backing, c.overlap)
                           : c.overlap;
  // The elastic curve the contact is on: Hertz's (R*, d_h), or after a plastic contact
  // yielded, the dented surface's (R_p, d - d_p). The contact radius a = sqrt(R d_e).
  NormalState ns{c.r_star, dh};
  if (law.yield_pressure > 0) ns = plasticNormal(law, c.r_star, dh, h);
  const double radius = ns.radius, de = ns.overlap;
  out.plastic = ns.plastic;
  const double root = std::sqrt(radius * de);  // m, the contact radius a
  const double sn = 2.0 * law.e_star * root;   // N/m, normal contact stiffness
  const double st = 8.0 * law.g_star * root;   // N/m, tangential contact stiffness
  // N/m: what the damping sees, the contact and its backing in series.
  const double s = backed ? sn * c.backing / (sn + c.backing) : sn;
  const double vn = c.velocity.dot(n);  // > 0: separating
  const Eigen::Vector3d vt = c.velocity - vn * n;

  // N: on an elastic curve 4/3 E* sqrt(R) d_e^1.5 (= k_b d_b on a backing); while yielding,
  // the plastic law's own.
  const double elastic = ns.plastic ? ns.force : 2.0 / 3.0 * sn * de;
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
  out.elastic_radius = radius;
  out.elastic_overlap = de;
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
  const double de = f.elastic_overlap;
  const double root = std::sqrt(f.elastic_radius * de);
  double energy =
      8.0 / 15.0 * law.e_star * root * de * de + 0.5 * 8.0 * law.g_star * root * xi.squaredNorm();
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
