// Breakable beam bonds between spheres (Brown, Chen & Ooi 2014; paper 2.2, 2.3).
//
// A bond is a cylinder of radius R_b = multiplier * sphere radius spanning the two centres
// (length L). Its stiffnesses are those of a short beam:
//   k_n = E A / L (axial), k_t = G A / L (each shear direction),
//   k_b = E I / L (each bending direction), k_tw = G J / L (torsion),
//   A = pi R_b^2, I = pi R_b^4 / 4, J = 2 I, G = E / (2 (1 + nu)).
// Two backends compute the same law (bond.backend):
// - kernel (default): explicit forces from the two spheres' relative motion, in one batched
//   pass over all bonds before each step, with the stress check in the same pass
//   (bond_kernel.hpp). Bonded pairs are filtered in the broadphase until their bond breaks.
// - constraint: a btGeneric6DofSpring2Constraint whose two frames sit at the bond's midpoint
//   with x along the bond, all six axes free and sprung with these stiffnesses. Bullet's own
//   breaking threshold is an impulse per solver row and cannot express a stress criterion, so
//   after every step the network reads each bond's force and moment (joint feedback). Kept
//   as the reference the kernel is tested against; about 6x slower.
//
// Both break a bond by the maximum-stress rule:
//   tension:     N/A + |M_b| R_b / I  > tensile strength     (N > 0 in tension)
//   shear:       |F_t|/A + |M_t| R_b / J > shear strength
//   compression: -N/A + |M_b| R_b / I > compressive strength
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/body.hpp"

class btGeneric6DofSpring2Constraint;
struct btJointFeedback;

namespace rm {

class BondKernel;
class ParamSet;
class Rng;
class PhysicsWorld;

enum class BondBackend : int { Kernel, Constraint };

// How each bond's strength factor (one draw per bond, scaling its three strengths) is drawn
// around 1 when bond.strength_cov > 0.
//   - Normal: 1 + cov z, z standard normal truncated at +-3, the factor kept above 0.05 (so
//     above cov ~0.3 the realised CoV falls below the key's).
//   - Weibull: (-ln u)^(1/m) / Gamma(1 + 1/m), u uniform in (0, 1): mean 1 and CoV exactly
//     the key's, the modulus m following from it (weibullModulusForCov); no truncation.
enum class StrengthDistribution : int { Normal, Weibull };

struct BondSpec {
  BondBackend backend = BondBackend::Kernel;  // see above
  double youngs_modulus = 60e6;               // Pa (formula A calibration, paper Table 6)
  double poisson_ratio = 0.25;                // - (paper 2.3: bond Poisson ratio 0.25)
  double radius_multiplier = 1.0;             // -, R_b = multiplier * smaller sphere radius
  double tensile_strength = 2.9e6;            // Pa
  double shear_strength = 2.9e6;              // Pa
  double compressive_strength = 2.9e6;        // Pa
  double strength_cov = 0.0;  // -, coefficient of variation of each bond's strengths (one
                              // draw per bond scales all three; strength_distribution gives
                              // its law, the mean is the strength keys'); 0: every bond the same
  StrengthDistribution strength_distribution = StrengthDistribution::Normal;  // see above
  double damping_ratio = 0.05;  // -, viscous damping of each spring as a fraction of the critical
                                // damping of the two-sphere pair on that axis. Only to calm the
                                // bond-scale rattle; the quasi-static bend test does not need it.
  bool exact_springs =
      true;  // constraint backend only. true: each spring row always delivers exactly its
             // spring-damper impulse (Bullet's BT_6DOF_FLAGS_USE_INFINITE_ERROR). false: Bullet's
             // default, a finite target velocity with the impulse only bounded by the spring's,
             // which lets the row act as a rigid velocity lock below that bound and makes the bonds
             // too stiff (kept to measure it; see notes/bonds-and-bend-test.md)
  bool bonded_spheres_collide = false;  // false: Bullet ignores contacts between two bonded
                                        // spheres while the bond lives (the bond is the whole
                                        // interaction). true: their contact acts in parallel
                                        // (kept to measure its effect on stiffness)
  int substeps = 1;  // kernel backend: bond steps per world step (bond_kernel.hpp); 1: the
                     // bonds step with the world
  bool set_strengths_equal = true;  // shear and compressive strengths follow the tensile one
                                    // (the paper sets all three to the "bond strength")

  double shearModulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  void registerParams(ParamSet& params, const std::string& prefix);
};

// The largest bond.strength_cov each distribution allows: normal 1 (its factor is clipped at
// 0.05, so larger values mostly pile bonds at the clip), Weibull 2 (modulus m = 0.54).
double maxStrengthCov(StrengthDistribution d);
const char* strengthDistributionName(StrengthDistribution d);
// Throws std::invalid_argument naming `<prefix>.strength_cov` and its allowed range when the
// value is outside [0, maxStrengthCov] for the spec's distribution.
void checkStrengthDistribution(const BondSpec& spec, const std::string& prefix = "bond");
// The Weibull modulus m whose CoV sqrt(Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1) is `cov`
// (0 < cov <= maxStrengthCov(Weibull)); the CoV falls monotonically with m, solved by bisection
// on log m to 1e-13 relative.
double weibullModulusForCov(double cov);
// The CoV of a Weibull distribution of modulus m (the inverse of the above).
double weibullCov(double m);
// One bond's strength factor (mean 1, CoV spec.strength_cov by spec.strength_distribution)
// from the generator: the draw BondNetwork::add makes. 1 without a draw when strength_cov is 0.
double drawStrengthFactor(const BondSpec& spec, Rng& rng);
// The same with the Weibull modulus already solved (ignored for the normal).
double drawStrengthFactor(const BondSpec& spec, double weibullModulus, Rng& rng);

// Section and stiffness of one bond.
struct BondSection {
  double radius = 0;    // m, R_b
  double length = 0;    // m, L (centre to centre)
  double area = 0;      // m^2, A
  double inertia = 0;   // m^4, I
  double polar = 0;     // m^4, J
  double k_normal = 0;  // N/m
  double k_shear = 0;   // N/m
  double k_bend = 0;    // N m/rad
  double k_twist = 0;   // N m/rad
};
BondSection bondSection(const BondSpec& spec, double sphereRadius, double length);

// The explicit stability limit of the bond law (either backend integrates it by symplectic
// Euler: v += F/m dt, then x += v dt). For one mode of frequency omega and damping ratio z the
// step is stable while omega dt < 2 (sqrt(1 + z^2) - z) (the root of the characteristic
// polynomial at -1). The stiffest modes of equal spheres (mass m, inertia I, lever l = L/2 from
// a centre to the bond's frame origin) with b bonds each in a square lattice:
//   - shear-rotation: every sphere turns the same way about the lattice normal; each bond's
//     shear spring is stretched by 2 l theta at the frame origin: omega^2 = 2 b k_t l^2 / I,
//     damped by b c_t l^2 / (I omega). With I = 0.4 m r^2 and l = r this is 5 b k_t / m,
//     i.e. 8 k_n / m for b = 4 and nu = 0.25: the stiffest mode of every formula's bond;
//   - bending: neighbours turn in opposite ways: omega^2 = 2 b k_b / I, damped by
//     b c_b / (I omega) (the stiffest only for bond.radius_multiplier above ~1.3);
//   - translation: neighbours move in opposite ways: omega^2 <= 4 (k_n + k_t) / m.
// The damping of each spring is the kernel's (2 zeta sqrt(k m_pair)); for the shear-rotation
// mode it is sqrt(10) zeta of that mode's critical damping at b = 4, so zeta = 0.05 lowers
// the limit by 15 %. Checked against the largest eigenvalue (and, damped, the spectral
// radius of the step map) of 10 x 6 and 6 x 1 lattices: formula A/B's bond (nu 0.25, zeta 0.05)
// is stable to factor dt sqrt(k_n/m) = 0.604 here and 0.609 in the lattice with b = 4, 0.894
// (0.897) with b = 2; undamped 0.707 (0.711).
struct BondStepLimit {
  double time_step = 0;   // s, the largest stable step
  double omega = 0;       // rad/s, the frequency of the mode that sets it
  const char* mode = "";  // "shear-rotation", "bending" or "translation"
};
BondStepLimit bondStableTimeStep(const BondSection& s, double sphereMass, double sphereInertia,
                                 double dampingRatio, int bondsPerSphere);
// Margin of a scene's bond step under that limit. The limit is exact for the linear bond law;
// what it leaves out (contacts with spheres in a bonded fragment, e.g. the Hertz bar contact
// whose peak stiffness is that of a bond, soft_contacts.hpp, and the bonds' geometric
// non-linearity at large turns) adds stiffness. 1.5 keeps the stiffest bond mode at
// omega dt <= 1.14 (factor 0.40 for the formulas' bonds), the bonded mill's default.
inline constexpr double kBondStepMargin = 1.5;
// The limit for a rectangular grid of equal touching spheres (BondedRibbon's) of radius r and
// mass m (I = 2/5 m r^2): b = 4 bonds per sphere inside a grid at least 3 x 3, fewer in a
// strip.
BondStepLimit gridBondStepLimit(const BondSpec& spec, double sphereRadius, double sphereMass,
                                int spheresLong, int spheresWide);
// Throws std::invalid_argument naming the key when the bond step dt is above
// limit / kBondStepMargin: solver.time_step when `fixedStep` (> 0) set it, else
// solver.time_step_factor (`factor` of `natural` = sqrt(m / k_n)).
void checkBondStep(double dt, double fixedStep, double factor, double natural,
                   const BondStepLimit& limit);

enum class BreakMode : int { Tension = 0, Shear = 1, Compression = 2 };
const char* breakModeName(BreakMode m);

// Resultants at the bond midpoint, in the bond frame (x from sphere a to sphere b).
struct BondLoad {
  double normal = 0;   // N, tension positive
  double shear = 0;    // N, magnitude of the transverse force
  double bending = 0;  // N m, magnitude of the bending moment
  double torsion = 0;  // N m, magnitude of the twisting moment
};
struct BondStress {
  double tensile = 0;      // Pa, N/A + |M_b| R/I
  double shear = 0;        // Pa, |F_t|/A + |M_t| R/J
  double compressive = 0;  // Pa, -N/A + |M_b| R/I
};
BondStress bondStress(const BondSection& s, const BondLoad& load);

struct BondStrength {
  double tensile = 0, shear = 0, compressive = 0;  // Pa
};
// The failure mode with the largest stress/strength ratio above 1, if any.
bool bondFails(const BondStress& stress, const BondStrength& strength, BreakMode* mode);

struct BrokenBond {
  double time = 0;     // s
  int bond = -1;       // index in the network (creation order)
  int a = -1, b = -1;  // sphere ids
  BreakMode mode = BreakMode::Tension;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, bond midpoint when it broke
  BondLoad load;
  BondStress stress;
};

// All bonds of a scene, with either backend. Owns its Bullet constraints or its kernel; the
// world must outlive it.
class BondNetwork {
 public:
  BondNetwork(PhysicsWorld& world, const BondSpec& spec, std::uint64_t seed);
  ~BondNetwork();
  BondNetwork(const BondNetwork&) = delete;
  BondNetwork& operator=(const BondNetwork&) = delete;

  // Bonds spheres a and b (ids chosen by the caller, e.g. sphere index in a ribbon) with
  // radii ra, rb at their current poses. Returns the bond index.
  int add(Body* a, int idA, double ra, Body* b, int idB, double rb);

  // After each world step. Constraint backend: reads every live bond's force and moment,
  // breaks the ones that fail and records them at `time`. Kernel backend: the bonds already
  // broke in the kernel's pass before the step (recorded at the start of that step); this
  // publishes them to broken(). Returns the number broken since the last call.
  int checkBreakage(double time);

  int size() const { return static_cast<int>(bonds_.size()); }
  int liveCount() const { return live_; }
  bool alive(int i) const;
  int sphereA(int i) const { return bonds_[i].idA; }
  int sphereB(int i) const { return bonds_[i].idB; }
  const BondSection& section(int i) const { return bonds_[i].section; }
  const BondStrength& strength(int i) const { return bonds_[i].strength; }
  // Load carried in the last step (from joint feedback, or the kernel's last pass), and the
  // bond frame's midpoint.
  BondLoad load(int i) const;
  Eigen::Vector3d midpoint(int i) const;
  const std::vector<BrokenBond>& broken() const { return broken_; }
  const BondSpec& spec() const { return spec_; }
  // J, the elastic energy 1/2 (k_n d_x^2 + k_t |d_yz|^2 + k_tw theta_x^2 + k_b |theta_yz|^2)
  // stored in the live bonds at the start of the last step (kernel: from the state its pass
  // read; constraint: from the loads of the last step, F^2 / 2k per axis, damping included).
  double storedEnergy() const;
  // J, the elastic energy the broken bonds held when they broke (the same measure), less
  // their axial compression (a compressed pair is left overlapping and Bullet's contact
  // pushes it apart, handing that energy back): lost from storedEnergy() at breakage,
  // dissipated as fracture in the model.
  double brokenEnergy() const;

 private:
  struct Bond {
    Body* a = nullptr;
    Body* b = nullptr;
    int idA = -1, idB = -1;
    BondSection section;
    BondStrength strength;
    std::unique_ptr<btGeneric6DofSpring2Constraint> constraint;
    std::unique_ptr<btJointFeedback> feedback;
  };
  void breakBond(int i);

  PhysicsWorld& world_;
  BondSpec spec_;
  std::unique_ptr<BondKernel> kernel_;  // kernel backend only
  std::uint64_t seed_;
  double weibullModulus_ = 0;  // -, from spec_.strength_cov when the distribution is Weibull
  std::uint64_t drawState_;
  std::vector<Bond> bonds_;
  std::vector<BrokenBond> broken_;
  double brokenEnergy_ = 0;  // J, constraint backend
  int live_ = 0;
};

// Connected components of the spheres 0..nSpheres-1 over the live bonds: component id per sphere
// (0..count-1, numbered in order of the smallest sphere id).
std::vector<int> fragmentLabels(const BondNetwork& bonds, int nSpheres, int* count);

}  // namespace rm
