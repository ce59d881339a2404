#include "bend/bend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/paper_reference.hpp"
#include "engine/world_health.hpp"
#include "run/run_io.hpp"
#include "run/run_loop.hpp"

namespace rm {
namespace {
// A pose of the test's frame moved by (x, y, z), m.
Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
}  // namespace

TimeStepLimits BendTestSpec::stepLimits() const {
  return ribbonStepLimits(solver.contact_model, resolvedRibbon(), resolvedBond());
}

double BendTestSpec::autoTimeStep() const {
  // Hertz contacts: the smaller of the bond's and the Rayleigh limit; the bond's governs for
  // both formulas (A 12.0 us against 19.5 us, B 3.55 us against 12.9 us).
  return time_step_factor * stepLimits().governing();
}

double BendTestSpec::firstBendingPeriod() const {
  const double k = eulerBernoulliSlope(*this, support.span);
  const RibbonSpec rb = resolvedRibbon();
  int between = 0;
  for (const Eigen::Vector3d& c : rb.centres()) {
    if (std::fabs(c.z()) < 0.5 * support.span) ++between;
  }
  const double mEff = 17.0 / 35.0 * between * rb.sphereMass();
  return 2 * std::numbers::pi * std::sqrt(mEff / k);
}

RibbonSpec BendTestSpec::formulaRibbon(Formula which) {
  return formulaBondedRibbon(which);
}

RibbonSpec BendTestSpec::resolvedRibbon() const {
  return ribbon.over(formulaRibbon(formula));
}

BondSpec BendTestSpec::resolvedBond() const {
  return resolveFormulaBond(bond, bond_overrides, formula);
}

void BendTestSpec::registerParams(ParamSet& p) {
  p.choice("ribbon.formula", &formula, {{"A", Formula::A}, {"B", Formula::B}},
           "ribbon formula; the ribbon's size and density and the paper's calibrated bond follow "
           "it unless set (A: r 0.9 mm, 50 x 20 mm, E 60 MPa, 2.9 MPa; B: r 0.45 mm, 50 x 26 mm, "
           "E 300 MPa, 4.5 MPa)");
  ribbon.registerParams(
      p, "ribbon", [this] { return formulaRibbon(formula); }, "ribbon.formula");
  registerFormulaBond(p, bond, bond_overrides, [this] { return formula; });
  p.real("support.span", &support.span, "m", "distance between the support axes", 1e-3, 1.0);
  p.real("support.radius", &support.radius, "m", "radius of the support cylinders", 1e-5, 0.05);
  p.real("blade.thickness", &blade.thickness, "m", "blade face extent along the ribbon", 1e-5,
         0.05);
  p.real("blade.height", &blade.height, "m", "blade body height", 1e-4, 0.1);
  p.real("blade.speed", &blade.speed, "m/s", "blade speed (down)", 1e-5, 10.0);
  p.real("blade.start_gap", &blade.start_gap, "m", "blade clearance above the ribbon at t = 0", 0.0,
         0.01);
  contact.registerParams(p, "contact");
  registerContactSolver(p, solver, "supports and blade included");
  p.real("solver.time_step", &solver.time_step, "s",
         "fixed time step; 0 = automatic (solver.time_step_factor * the governing limit)", 0.0,
         1e-3);
  registerTimeStepFactor(p, &time_step_factor,
                         "sqrt(sphere mass / bond k_n), with contact.model hertz of the smaller "
                         "of that and the ribbon sphere's Rayleigh time step (the bond's governs "
                         "for A and B: 12.0 us against 19.5 us, 3.55 us against 12.9 us; a "
                         "one-row strip's bonds are stable up to 0.89)");
  p.integer("solver.iterations", &solver.iterations, "-", "sequential-impulse iterations", 1, 1000);
  p.real("run.max_displacement", &max_displacement, "m",
         "blade travel after touching at which the run ends", 1e-5, 0.05);
  p.real("run.drop_fraction", &drop_fraction, "-",
         "the run ends when bonds have broken and the force is below this fraction of the peak",
         0.0, 1.0);
  p.real("run.transient_periods", &transient_periods, "-",
         "first bending periods after touching whose forces are the contact transient, not the "
         "peak",
         0.0, 100.0);
  p.real("run.max_transient_fraction", &max_transient_fraction, "-",
         "a transient above this fraction of the peak marks the run not quasi-static", 0.0, 10.0);
  p.real("run.sample_interval", &sample_interval, "m", "blade travel per force sample", 1e-8, 1e-3);
  p.seed("run.seed", &seed, "seed of the bond strength draws");
}

void BendTestSpec::validate() const {
  const RibbonSpec rb = resolvedRibbon();
  rb.check("ribbon");
  if (rb.sphereCount() > kBendTestMaxSpheres) {
    throw std::invalid_argument(
        "ribbon.length, ribbon.width: a ribbon of " + std::to_string(rb.spheresLong()) + " x " +
        std::to_string(rb.spheresWide()) + " = " + std::to_string(rb.sphereCount()) +
        " spheres is more than the bend test's " + std::to_string(kBendTestMaxSpheres) +
        " (its broadphase's bodies); shorten or narrow it (calibrate: calibration.rows)");
  }
  const double d = rb.sphereDiameter();
  const std::string span = "support.span = " + formatReal(support.span) + " m";
  if (rb.gridLength() < support.span + d) {
    throw std::invalid_argument(
        "ribbon.length, support.span: the ribbon (" + std::to_string(rb.spheresLong()) +
        " spheres, " + formatReal(rb.gridLength()) +
        " m) must be longer than the span between the supports by at least one sphere diameter "
        "to rest on both (" +
        span + ", sphere diameter " + formatReal(d) + " m from ribbon.sphere_radius)");
  }
  const double gap = support.span - 2 * support.radius;
  if (!(gap > 0)) {
    throw std::invalid_argument("support.radius, support.span: supports of radius " +
                                formatReal(support.radius) + " m overlap at " + span +
                                " (2 x support.radius must be less than support.span)");
  }
  if (!(blade.thickness < gap)) {
    throw std::invalid_argument(
        "blade.thickness, support.span: a blade " + formatReal(blade.thickness) +
        " m thick does not fit between the supports (support.span - 2 x support.radius = " +
        formatReal(gap) + " m): it would press the ribbon onto them");
  }
  const BondSpec bd = resolvedBond();
  if (bd.substeps != 1 && bd.backend != BondBackend::Kernel) {
    throw std::invalid_argument("bond.substeps, bond.backend: " + std::to_string(bd.substeps) +
                                " sub-steps need bond.backend: kernel (constraint bonds take 1)");
  }
  checkBondBackend(solver.contact_model, bd.backend);
  if (!(sample_interval < max_displacement)) {
    throw std::invalid_argument("run.sample_interval, run.max_displacement: a force sample every " +
                                formatReal(sample_interval) +
                                " m of travel must be shorter than the travel (" +
                                formatReal(max_displacement) + " m)");
  }
}

Eigen::Isometry3d BendTestSpec::ribbonPose(double z) {
  // Ribbon frame (ribbon.hpp) to the test's: its length along x, width along y, thickness z.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << 0, 0, 1,  //
      1, 0, 0,               //
      0, 1, 0;
  pose.translation() = Eigen::Vector3d(0, 0, z);
  return pose;
}

BendTestScene::BendTestScene(const BendTestSpec& spec) : spec_(spec) {
  const RibbonSpec ribbonSpec = spec.resolvedRibbon();
  const double r = ribbonSpec.sphere_radius;
  const double R = spec.support.radius;
  const double half = 0.5 * spec.support.span;
  spec.validate();
  dt_ = spec.contactTimeStep();
  SolverSpec solver = spec.solver;
  solver.time_step = dt_;
  // Supports and blade span the ribbon's width and 2 mm beyond each edge.
  const double across = ribbonSpec.gridWidth() + 4e-3;
  // Exact-AABB broadphase over a box holding the test, ribbon width included (the default one
  // pairs every two spheres of the ribbon; physics_world.hpp). Bodies outside it pile up on
  // its boundary, where every pair overlaps: a wide ribbon took minutes to build. It holds at
  // most 16384 bodies: validate() limits the ribbon to kBendTestMaxSpheres.
  solver.broadphase_half_extent =
      std::max({0.1, ribbonSpec.gridLength(), across, spec.blade.height + 0.02});
  // Nothing in the test moves more than a micrometre a step: AABBs of the current poses.
  solver.swept_aabbs = false;
  world_ = std::make_unique<PhysicsWorld>(spec.contact, solver);

  // Supports: capsules along y (a capsule is a segment plus a radius, so contacts with
  // spheres are exact; a cylinder shape would carry Bullet's 4 cm default margin).
  btCollisionShape* supportShape = world_->capsuleShape(R, across);
  BodyInfo steel;
  steel.material = Material::Steel;
  steel.tag = kSupportTag;
  for (int k = 0; k < 2; ++k) {
    steel.index = k;
    supports_[k] = world_->addStatic(supportShape, at(k == 0 ? -half : half, 0, 0), steel);
  }

  // The ribbon rests on the supports: its mid-plane at the lowest height where no sphere
  // overlaps a support. With the grid centred, the supports fall between two sphere centres
  // and only the inner one of each pair touches.
  double z = R;  // at least clear of the supports' tops
  for (const Eigen::Vector3d& c : ribbonSpec.centres()) {
    for (double xc : {-half, half}) {
      const double dx = std::fabs(c.z() - xc);
      if (dx < r + R) z = std::max(z, std::sqrt((r + R) * (r + R) - dx * dx));
    }
  }
  ribbon_ = std::make_unique<BondedRibbon>(*world_, ribbonSpec, spec.resolvedBond(),
                                           BendTestSpec::ribbonPose(z), spec.seed);

  // Blade: a box whose bottom face (thickness along x) sits start_gap above the highest
  // sphere surface under it. Bullet rounds a box's edges by its margin; a 2 um margin keeps
  // the face flat to that (the default 4 cm margin is larger than the blade).
  const double t2 = 0.5 * spec.blade.thickness;
  btCollisionShape* bladeShape = world_->boxShape(
      Eigen::Vector3d(t2, 0.5 * across, 0.5 * spec.blade.height), std::min(2e-6, 0.5 * t2));
  double top = -1e9;
  for (const Eigen::Vector3d& c : ribbonSpec.centres()) {
    const double dx = std::max(0.0, std::fabs(c.z()) - t2);
    if (dx < r) top = std::max(top, z + std::sqrt(r * r - dx * dx));
  }
  if (top < -1e8) top = z + r;
  bladeStartZ_ = top + spec.blade.start_gap;
  touchTravel_ = spec.blade.start_gap;
  steel.tag = kBladeTag;
  steel.index = 0;
  blade_ =
      world_->addKinematic(bladeShape, at(0, 0, bladeStartZ_ + 0.5 * spec.blade.height), steel);
  nextSampleTravel_ = spec.sample_interval;
  // The region a sphere can be in: the rig (ribbon, supports, blade at the start) and 0.2 m
  // around it.
  const double hx = std::max(0.5 * ribbonSpec.gridLength(), half + R);
  rig_ = Eigen::AlignedBox3d(Eigen::Vector3d(-hx, -0.5 * across, -R),
                             Eigen::Vector3d(hx, 0.5 * across, bladeStartZ_ + spec.blade.height));
  rig_.min() -= Eigen::Vector3d::Constant(0.2);
  rig_.max() += Eigen::Vector3d::Constant(0.2);
}

BendTestScene::~BendTestScene() {
  ribbon_.reset();  // its bodies and bonds leave the world before the world goes
}

double BendTestScene::bladeBottom() const {
  return bladeStartZ_ - spec_.blade.speed * time_;
}

double BendTestScene::displacement() const {
  return spec_.blade.speed * time_ - touchTravel_;
}

double BendTestScene::effectiveHalfSpan() const {
  return spanWeight_ > 0 ? spanMoment_ / spanWeight_ : 0.0;
}

void BendTestScene::moveBlade() {
  const double zNext = bladeStartZ_ - spec_.blade.speed * (time_ + dt_);
  PhysicsWorld::setKinematicPose(blade_, at(0, 0, zNext + 0.5 * spec_.blade.height));
}

void BendTestScene::measureContacts() {
  // Contact forces of this step (impulse / dt, engine/contact_probe.hpp), on the blade from
  // the ribbon and on each support.
  bladeProbe_.measure(*world_);
  supportProbe_.measure(*world_);
  bladeForce_ = bladeProbe_.reading(0).force.z();
  supportForce_ = 0;
  const bool intact = ribbon_->bonds().broken().empty();
  for (int k = 0; k < 2; ++k) {
    const ContactReading& c = supportProbe_.reading(k);
    supportForce_ += -c.force.z();  // on the ribbon
    if (intact && c.normal_force > 0) {
      // A frictionless reaction's line passes through the sphere centre, so on the ribbon's
      // mid-plane it acts at the centre's x: the span between the reactions.
      spanWeight_ += c.normal_force;
      spanMoment_ += c.normal_force * std::fabs(c.partner_centre.x());
    }
  }
}

void BendTestScene::sample() {
  accForce_ += bladeForce_;
  accSupport_ += supportForce_;
  accDisp_ += displacement();
  ++accCount_;
  const double travel = spec_.blade.speed * time_;
  if (travel < nextSampleTravel_) return;
  nextSampleTravel_ += spec_.sample_interval;
  ForceSample s;
  s.time = time_;
  s.displacement = accDisp_ / accCount_;
  s.force = accForce_ / accCount_;
  s.support_force = accSupport_ / accCount_;
  s.bonds_broken = static_cast<int>(ribbon_->bonds().broken().size());
  samples_.push_back(s);
  accForce_ = accSupport_ = accDisp_ = 0;
  accCount_ = 0;
  // The bending peak is only looked for after the first contact's transient.
  if (s.displacement >= spec_.transientTravel()) peak_ = std::max(peak_, s.force);
  checkEnd();
}

void BendTestScene::checkEnd() {
  const ForceSample& s = samples_.back();
  if (s.bonds_broken > 0 && peak_ > 0 && s.force < spec_.drop_fraction * peak_) {
    status_ = RunStatus::Finished;
    statusMessage_ = "force dropped after breakage";
  } else if (s.displacement > spec_.max_displacement) {
    status_ = RunStatus::Finished;
    statusMessage_ = "reached run.max_displacement";
  }
}

void BendTestScene::checkHealth() {
  // Every sphere stays within 0.2 m of the rig (rig_): a sphere beyond has been flung out of
  // the test, and a non-finite state means the step was too large for the bonds.
  const auto fault = findUnhealthyBody(*world_, rig_);
  if (!fault) return;
  status_ = RunStatus::Unstable;
  char buf[320];
  const Eigen::Vector3d& p = fault->position;
  if (fault->finite) {
    std::snprintf(buf, sizeof buf,
                  "sphere %d left the rig at t = %.6g s: at (%.4g, %.4g, %.4g) m, more than 0.2 m "
                  "from the supports and blade (x along the ribbon, y across, z up; a bond or "
                  "contact threw it: lower solver.time_step_factor or blade.speed)",
                  fault->index, time_, p.x(), p.y(), p.z());
  } else {
    std::snprintf(buf, sizeof buf,
                  "sphere %d has a non-finite position or velocity at t = %.6g s: the time step "
                  "is too large for the bonds (lower solver.time_step_factor or solver.time_step)",
                  fault->index, time_);
  }
  statusMessage_ = buf;
}

void BendTestScene::step() {
  if (done()) return;
  moveBlade();
  world_->step();
  time_ += dt_;
  ++steps_;
  ribbon_->bonds().checkBreakage(time_);
  measureContacts();
  sample();
  if ((steps_ & 63) == 0 || done()) checkHealth();
}

double elasticSlope(const std::vector<ForceSample>& samples, double peak, double lo, double hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const ForceSample& s : samples) {
    if (s.bonds_broken > 0) break;
    if (s.force < lo * peak || s.force > hi * peak) continue;
    sx += s.displacement;
    sy += s.force;
    sxx += s.displacement * s.displacement;
    sxy += s.displacement * s.force;
    ++n;
  }
  if (n < 3) return 0;
  const double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : 0.0;
}

BendTestResult runBendTest(const BendTestSpec& spec, const BendRunOptions& options) {
  BendTestScene scene(spec);
  RunLoop<BendTestScene> loop;
  loop.label = "bend_test";
  loop.end_time = (spec.max_displacement + spec.blade.start_gap) / spec.blade.speed;  // at most
  loop.progress = options.progress;
  loop.stop_on_interrupt = options.stopOnInterrupt;
  loop.progress_every = 1024;
  if (options.observer) loop.observer = options.observer;
  loop.progress_text = [](const BendTestScene& s) {
    char buf[160];
    const double f = s.samples().empty() ? 0.0 : s.samples().back().force;
    std::snprintf(buf, sizeof buf, "d %.3f mm, F %.3f N (peak %.3f), %d bonds broken",
                  1e3 * s.displacement(), f, s.peakForce(),
                  static_cast<int>(s.ribbon().bonds().broken().size()));
    return std::string(buf);
  };
  BendTestResult r;
  static_cast<RunRecord&>(r) = loop.run(scene);
  r.seed = spec.seed;
  r.time_step = scene.dt();
  r.bond_time_step = spec.timeStep();
  r.threads = scene.threads();
  r.samples = scene.samples();
  r.broken = scene.ribbon().bonds().broken();
  const double window = spec.transientTravel();
  for (const ForceSample& s : r.samples) {
    if (s.bonds_broken > 0 && r.first_break_displacement < 0) {
      r.first_break_displacement = s.displacement;
    }
    if (s.displacement < window) {
      if (s.bonds_broken > 0) r.quasi_static = false;
      continue;
    }
    if (s.force > r.peak_force) {
      r.peak_force = s.force;
      r.displacement_at_peak = s.displacement;
    }
  }
  r.elastic_slope = elasticSlope(r.samples, r.peak_force, 0.1, 0.5);
  // The transient: how far the force rises above the elastic line within the window (at a
  // quasi-static speed the force there is the elastic rise itself, and this is ~0).
  for (const ForceSample& s : r.samples) {
    if (s.displacement >= window) break;
    const double excess = s.force - r.elastic_slope * std::max(0.0, s.displacement);
    r.contact_transient = std::max(r.contact_transient, excess);
  }
  if (r.contact_transient > spec.max_transient_fraction * r.peak_force) r.quasi_static = false;
  if (!r.quasi_static && r.status == RunStatus::Finished) {
    r.message += "; not quasi-static: the first contact's transient (" +
                 std::to_string(r.contact_transient) +
                 " N above the elastic line) exceeds run.max_transient_fraction of the peak or "
                 "broke bonds (lower blade.speed)";
  }
  if (r.broken.empty() && r.status == RunStatus::Finished) {
    r.message += "; no bond broke within the blade's travel (run.max_displacement = " +
                 formatReal(spec.max_displacement) +
                 " m after touching): no breakage force, peak_force_N is null";
  }
  r.bonds_total = scene.ribbon().bonds().size();
  r.fragments = scene.ribbon().fragmentCount();
  r.spheres = scene.ribbon().sphereCount();
  r.effective_span = 2 * scene.effectiveHalfSpan();
  return r;
}

double eulerBernoulliSlope(const BendTestSpec& spec, double span) {
  const RibbonSpec ribbon = spec.resolvedRibbon();
  const BondSpec bond = spec.resolvedBond();
  const BondSection s = bondSection(bond, ribbon.sphere_radius, 2 * ribbon.sphere_radius);
  const double I = ribbon.spheresWide() * s.inertia;
  return 48.0 * bond.youngs_modulus * I / (span * span * span);
}

double beamEstimatePeak(const BendTestSpec& spec, double span) {
  const RibbonSpec ribbon = spec.resolvedRibbon();
  const BondSpec bond = spec.resolvedBond();
  const double Rb = bond.radius_multiplier * ribbon.sphere_radius;
  return ribbon.spheresWide() * bond.tensile_strength * std::numbers::pi * Rb * Rb * Rb / span;
}

double paperSimulatedPeak(Formula f) {
  return paperAdoptedBond(formulaName(f)).breakage_force;
}
double paperMeasuredMean(Formula f) {
  return paperBreakageForces(formulaName(f)).mean;
}

std::string forceCsv(const std::vector<ForceSample>& samples) {
  std::ostringstream out;
  out << "time_s,displacement_m,force_N,support_force_N,bonds_broken\n";
  char buf[200];
  for (const ForceSample& s : samples) {
    std::snprintf(buf, sizeof buf, "%.7f,%.9e,%.6e,%.6e,%d\n", s.time, s.displacement, s.force,
                  s.support_force, s.bonds_broken);
    out << buf;
  }
  return out.str();
}

std::string brokenBondsCsv(const std::vector<BrokenBond>& broken) {
  std::ostringstream out;
  out << "time_s,bond,sphere_a,sphere_b,mode,x_m,y_m,z_m,normal_N,shear_N,bending_Nm,"
         "torsion_Nm,tensile_stress_Pa,shear_stress_Pa,compressive_stress_Pa\n";
  char buf[400];
  for (const BrokenBond& b : broken) {
    std::snprintf(buf, sizeof buf,
                  "%.7f,%d,%d,%d,%s,%.6e,%.6e,%.6e,%.5e,%.5e,%.5e,%.5e,%.5e,%.5e,%.5e\n", b.time,
                  b.bond, b.a, b.b, breakModeName(b.mode), b.position.x(), b.position.y(),
                  b.position.z(), b.load.normal, b.load.shear, b.load.bending, b.load.torsion,
                  b.stress.tensile, b.stress.shear, b.stress.compressive);
    out << buf;
  }
  return out.str();
}

nlohmann::json bendTestSummaryJson(const BendTestSpec& spec, const BendTestResult& r) {
  nlohmann::json j;
  j["scene"] = "bend_test";
  writeRunRecord(j, r);
  j["formula"] = formulaName(spec.formula);
  // Without a broken bond the largest force is where the blade stopped, not a breakage force:
  // the peak and the break are null (status_message says so), never a number that reads like
  // a measurement.
  const bool broke = !r.broken.empty();
  const auto orNull = [](bool defined, double v) { return defined ? nlohmann::json(v) : nullptr; };
  j["peak_force_N"] = orNull(broke, r.peak_force);
  j["displacement_at_peak_m"] = orNull(broke, r.displacement_at_peak);
  j["largest_force_N"] = r.peak_force;
  j["contact_transient_N"] = r.contact_transient;
  j["transient_travel_m"] = spec.transientTravel();
  j["quasi_static"] = r.quasi_static;
  j["elastic_slope_N_per_m"] = r.elastic_slope;
  j["first_break_displacement_m"] = orNull(broke, r.first_break_displacement);
  int modes[3] = {0, 0, 0};
  for (const BrokenBond& b : r.broken) ++modes[static_cast<int>(b.mode)];
  j["bonds_total"] = r.bonds_total;
  j["bonds_broken"] = static_cast<int>(r.broken.size());
  j["bonds_broken_by_mode"] = {
      {"tension", modes[0]}, {"shear", modes[1]}, {"compression", modes[2]}};
  j["fragments"] = r.fragments;
  j["spheres"] = r.spheres;
  const RibbonSpec ribbon = spec.resolvedRibbon();
  const BondSpec bond = spec.resolvedBond();
  j["spheres_long"] = ribbon.spheresLong();
  j["spheres_wide"] = ribbon.spheresWide();
  j["sphere_radius_m"] = ribbon.sphere_radius;
  j["ribbon_density_kg_m3"] = ribbon.density;
  j["bond_youngs_modulus_Pa"] = bond.youngs_modulus;
  j["bond_tensile_strength_Pa"] = bond.tensile_strength;
  j["bond_time_step_s"] = r.bond_time_step;
  writeSolverSummary(j, spec.solver.contact_model, r.threads, spec.stepLimits());
  j["bond_backend"] = bond.backend == BondBackend::Kernel ? "kernel" : "constraint";
  j["bond_substeps"] = bond.substeps;
  j["effective_span_m"] = r.effective_span;
  j["reference"] = {
      {"euler_bernoulli_slope_nominal_span_N_per_m", eulerBernoulliSlope(spec, spec.support.span)},
      {"euler_bernoulli_slope_effective_span_N_per_m",
       r.effective_span > 0 ? eulerBernoulliSlope(spec, r.effective_span) : 0.0},
      {"beam_estimate_peak_nominal_span_N", beamEstimatePeak(spec, spec.support.span)},
      {"beam_estimate_peak_effective_span_N",
       r.effective_span > 0 ? beamEstimatePeak(spec, r.effective_span) : 0.0},
      {"paper_simulated_peak_N", paperSimulatedPeak(spec.formula)},
      {"paper_measured_mean_N", paperMeasuredMean(spec.formula)},
      {"source", "paper Tables 5-7 (data/paper)"}};
  return j;
}

}  // namespace rm
