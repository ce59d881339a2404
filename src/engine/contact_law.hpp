// The contact law of every soft (penalty) contact: EDEM's default Hertz-Mindlin (no slip) model
// with the damping of Tsuji et al. (1992), from the materials (Table 2) and the pair's
// restitution, friction and rolling friction (Table 3). It knows nothing of bodies or of
// Bullet: a caller finds a contact's geometry and relative motion, this gives the forces.
//
//   normal:     F_n = 4/3 E* sqrt(R* d) d  -  2 sqrt(5/6) beta sqrt(S_n m*) v_n,
//               S_n = 2 E* sqrt(R* d)
//   tangential: F_t = -S_t xi  -  2 sqrt(5/6) beta sqrt(S_t m*) v_t,   |F_t| <= mu F_n,
//               S_t = 8 G* sqrt(R* d), xi the tangential spring: the slip accumulated over the
//               contact, turned into the current tangent plane each step
//   rolling:    a torque of magnitude mu_r R_i F_n on each body i against the relative
//               rotation (EDEM's constant directional model), R_i the distance from the body's
//               centre to the contact point
//   beta = -ln e / sqrt(ln^2 e + pi^2);  E* = 1/((1-nu_1^2)/E_1 + (1-nu_2^2)/E_2),
//   G* = 1/((2-nu_1)/G_1 + (2-nu_2)/G_2), R* = 1/(1/R_1 + 1/R_2), m* = 1/(1/m_1 + 1/m_2)
//   (a wall or a prescribed body: R = infinity, m = infinity).
//
// The damping term can pull during the last part of a contact, when the spheres already
// separate and the elastic force has fallen under the damping's. EDEM's law keeps that pull:
// it is what makes the rebound speed over the impact speed equal to e (an independent RK4
// integration of the normal equation gives e to 1e-8 for e = 0.05-0.9). Clamping F_n at zero
// (`limit_tension`, LIGGGHTS' limitForce) drops the pull's impulse and the rebound comes out
// faster: 0.472 for e = 0.4 and 0.397 for e = 0.3. Friction and rolling take max(F_n, 0).
//
// A backed contact (ContactPoint::backing > 0): one body rests on a massless Winkler backing
// of stiffness k_b (N/m, per contact), a surface that gives locally and along the contact
// normal, such as the mill's sieve mesh. The Hertz contact and the backing are in series: the
// elastic normal force F satisfies F = 4/3 E* sqrt(R*) d_h^(3/2) = k_b d_b with
// d_h + d_b = d, the overlap of the geometry. Then
//   - the Hertz overlap d_h sets the contact's size, so S_n = 2 E* sqrt(R* d_h) and
//     S_t = 8 G* sqrt(R* d_h) (the backing is normal only: the mesh is taken as rigid in its
//     own plane, so friction's spring is Mindlin's of the real contact patch);
//   - Tsuji's damping takes the series normal stiffness S = 1 / (1/S_n + 1/k_b) in place of
//     S_n (the backing has no damper of its own: a dashpot on a massless backing would make
//     d_b a state of every contact, and the mesh's own damping is not known);
//   - the stored energy adds F^2 / (2 k_b).
// backing = 0 is a rigid backing: the law above, to the bit.
//
// A plastic contact (HertzMindlinLaw::yield_pressure p_y > 0): Thornton's (1997) elastic -
// perfectly plastic normal law in place of Hertz's elastic force. The contact is Hertz's until
// its largest pressure, 2 E* a / (pi R*) with a the contact radius, reaches p_y, at
//   d_y = R* (pi p_y / (2 E*))^2,  F_y = 4/3 E* sqrt(R*) d_y^1.5;
// beyond, the pressure stays p_y where it would exceed it and the force grows linearly,
//   F = F_y + pi p_y R* (d - d_y)                         (loading past d_y);
// unloading from the largest overlap d_m (force F_m) is elastic on a flatter, dented surface,
//   F = 4/3 E* sqrt(R_p) (d - d_p)^1.5,  R_p = 4 E* / (3 F_m) ((2 F_m + F_y) / (2 pi p_y))^1.5,
//   d_p = d_m - (3 F_m / (4 E* sqrt(R_p)))^(2/3)          (the dent's depth),
// and reloading runs back up that curve until d_m. The contact radius is a = sqrt(R* d) while
// loading and sqrt(R_p (d - d_p)) after (the two meet at d_m), and Mindlin's and Tsuji's
// stiffnesses take it: S_n = 2 E* a, S_t = 8 G* a, so below yield the law is the elastic one
// above, to the bit. The work of the plastic flow is lost; the damping from the restitution
// acts as well (at impacts below the yield speed the restitution is still e). The history
// (d_m, F_m) lives in the contact's ContactHistory, with the tangential spring; a contact
// that opens forgets its dent. A plastic contact on a backing is not modelled (refused by
// the scenes that offer both).
#pragma once

#include <Eigen/Dense>

#include "engine/materials.hpp"

namespace rm {

struct HertzMindlinLaw {
  double e_star = 0;    // Pa, effective Young's modulus of the pair
  double g_star = 0;    // Pa, effective shear modulus of the pair
  double beta = 0;      // -, damping ratio from the restitution (0: elastic)
  double friction = 0;  // -, Coulomb coefficient
  double rolling = 0;   // -, rolling friction coefficient
  // true: F_n >= 0 (no pull at the end of a contact; the rebound exceeds e, see above).
  bool limit_tension = false;
  // Pa: Thornton's limiting contact pressure (0: elastic, Hertz). The pair's
  // ContactPairSpec::yield_pressure.
  double yield_pressure = 0;

  // The law of the pair (a, b) from their materials and the pair's entry of `pairs`.
  static HertzMindlinLaw between(Material a, Material b, const InteractionSpec& pairs);
  // The same from explicit properties (tests, materials outside the table).
  static HertzMindlinLaw between(const MaterialSpec& a, const MaterialSpec& b,
                                 const ContactPairSpec& pair);
};

// One contact at the start of a step, between body A and body B.
struct ContactPoint {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // -, unit, from B towards A
  double overlap = 0;                                 // m, > 0 while in contact
  double r_star = 0;                                  // m, effective radius
  double m_star = 0;                                  // kg, effective mass
  // m/s: A's surface velocity minus B's, both at the contact point.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  // rad/s: A's angular velocity minus B's (the rolling torque opposes it).
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  // N/m: stiffness of the backing in series with the contact (seriesBacking of the two
  // bodies'); 0 is a rigid backing.
  double backing = 0;
};

// What a contact remembers from step to step: its tangential spring and, for a plastic law,
// the largest overlap and force reached (zero when the contact is new).
struct ContactHistory {
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();  // m, the tangential spring
  double max_overlap = 0;                        // m, d_m of a plastic contact
  double max_force = 0;                          // N, F_m, the elastic-plastic force at d_m
};

struct ContactForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();       // N, on A at the contact point
  double normal = 0;                                     // N, signed normal part (< 0: pull)
  Eigen::Vector3d tangential = Eigen::Vector3d::Zero();  // N, on A, in the tangent plane
  // N: mu_r max(F_n, 0) times the unit relative rotation. Body A takes the torque
  // -R_A * rolling_per_radius, body B +R_B * rolling_per_radius.
  Eigen::Vector3d rolling_per_radius = Eigen::Vector3d::Zero();
  bool sliding = false;      // the tangential force is at the Coulomb limit
  double hertz_overlap = 0;  // m, the Hertz contact's share of the overlap (all of it unbacked)
  double backing_deflection = 0;  // m, the backing's share, F / k_b (0 unbacked)
  // The elastic curve the contact is on: F = 4/3 E* sqrt(elastic_radius) elastic_overlap^1.5
  // (R* and d_h for an elastic contact; R_p and d - d_p after a plastic one yielded).
  double elastic_radius = 0;   // m
  double elastic_overlap = 0;  // m
  bool plastic = false;        // loading past the yield overlap this step
};

// The forces of one contact over the step dt (s) that starts now. `xi` (m) is the contact's
// tangential spring, zero when the contact is new; it is advanced by this step's slip.
// `history` holds the spring and the plastic law's largest overlap; both advance.
ContactForce hertzMindlin(const HertzMindlinLaw& law, const ContactPoint& contact,
                          ContactHistory& history, double dt);
// The same keeping only the spring: for elastic laws (a plastic law needs the history above;
// given one here it throws std::logic_error).
ContactForce hertzMindlin(const HertzMindlinLaw& law, const ContactPoint& contact,
                          Eigen::Vector3d& xi, double dt);

// Thornton's yield point of a contact: the overlap d_y (m) and force F_y (N) at which the
// largest pressure of a Hertz contact of E* (Pa) and R* (m) reaches p_y (Pa).
struct YieldPoint {
  double overlap = 0, force = 0;
};
YieldPoint yieldPoint(double eStar, double rStar, double yieldPressure);

// J: the elastic energy a contact holds after hertzMindlin gave `force` with the spring `xi`:
// 8/15 E* sqrt(R) d^(5/2) on the elastic curve it is on (R*, d_h; R_p, d - d_p after
// yielding) + 1/2 S_t |xi|^2, plus F^2 / (2 k_b) in a backing.
double contactEnergy(const HertzMindlinLaw& law, const ContactPoint& contact,
                     const ContactForce& force, const Eigen::Vector3d& xi);

// N/m: the backing of a contact between two bodies of backings a and b (N/m, 0 rigid): the
// two in series, or the one that is not rigid, or 0 (rigid) if neither gives.
double seriesBacking(double a, double b);

// m: the Hertz share d_h of an overlap d (m) in series with a backing k_b > 0 (N/m), for
// Hertz's coefficient c = 4/3 E* sqrt(R*) (N/m^1.5): the root of c d_h^1.5 = k_b (d - d_h).
double hertzShareOfOverlap(double hertzCoefficient, double backing, double overlap);

// s: Rayleigh's time step of a sphere of radius r (m) and material m, the time a Rayleigh
// wave takes to cross it: pi r sqrt(rho / G) / (0.1631 nu + 0.8766). EDEM and most DEM codes
// take a fraction of it (typically 20-40 %) as the contact step.
double rayleighTimeStep(double radius, const MaterialSpec& material);

}  // namespace rm
