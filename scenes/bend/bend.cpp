#include "bend/bend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "core/config.hpp"
#include "engine/world_health.hpp"
#include "run/run_loop.hpp"
#include "run/scene_report.hpp"

namespace rm {
namespace {
// A pose of the test's frame moved by (x, y, z), m.
Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
}  // namespace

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
  // The orientation update by its series (physics_world.hpp): 18 % of the formula-A test's
  // time went into Bullet's sin, cos and inertia update, for spheres turning < 1e-4 rad a step.
  solver.series_integration = true;
  world_ = std::make_unique<PhysicsWorld>(spec.contact, solver);
  threads_ = world_->threads();

  // Supports: capsules along y (a capsule is a segment plus a radius, so contacts with
  // spheres are exact; a cylinder shape would carry Bullet's 4 cm default margin).
  Shape* supportShape = world_->capsuleShape(R, across);
  BodyInfo steel;
  steel.material = Material::Steel;
  steel.tag = kSupportTag;
  for (int k = 0; k < 2; ++k) {
    steel.index = k;
    supports_[k] = world_->addStatic(supportShape, at(k == 0 ? -half : half, 0, 0), steel);
  }

  // The ribbon rests on the supports: its mid-plane at the lowest height where no sphere
  // overlaps a support. With the grid centred, the supports fall between two sphere centres
  // and only the inner one of each pair touches (of the lowest layer: a sphere's centre is
  // c.y() above the mid-plane, ribbon frame y being the test's z).
  const double below = 0.5 * ribbonSpec.thickness() - r;  // m, lowest centres under mid-plane
  double z = R + below;                                   // at least clear of the supports' tops
  for (const Eigen::Vector3d& c : ribbonSpec.centres()) {
    for (double xc : {-half, half}) {
      const double dx = std::fabs(c.z() - xc);
      if (dx < r + R) z = std::max(z, std::sqrt((r + R) * (r + R) - dx * dx) - c.y());
    }
  }
  midPlaneAboveLowest_ = below;
  ribbon_ = std::make_unique<BondedRibbon>(*world_, ribbonSpec, spec.resolvedBond(),
                                           BendTestSpec::ribbonPose(z), spec.seed);

  // Blade: a box whose bottom face (thickness along x) sits start_gap above the highest
  // sphere surface under it. Bullet rounds a box's edges by its margin; a 2 um margin keeps
  // the face flat to that (the default 4 cm margin is larger than the blade).
  const double t2 = 0.5 * spec.blade.thickness;
  Shape* bladeShape = world_->boxShape(Eigen::Vector3d(t2, 0.5 * across, 0.5 * spec.blade.height),
                                       std::min(2e-6, 0.5 * t2));
  double top = -1e9;
  for (const Eigen::Vector3d& c : ribbonSpec.centres()) {
    const double dx = std::max(0.0, std::fabs(c.z()) - t2);
    if (dx < r) top = std::max(top, z + c.y() + std::sqrt(r * r - dx * dx));
  }
  if (top < -1e8) top = z + 0.5 * ribbonSpec.thickness();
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
      // A frictionless reaction's line passes through the support's axis and the sphere
      // centre, so on the ribbon's mid-plane it acts where that line crosses it: at the
      // centre's x with one layer, farther out by the slope of the line times the height of
      // the mid-plane above the lowest layer's centres with more: the span between the
      // reactions.
      double x = std::fabs(c.partner_centre.x());
      if (midPlaneAboveLowest_ > 0 && c.partner_centre.z() > 0) {
        const double axis = 0.5 * spec_.support.span;
        x = axis + (x - axis) * (1 + midPlaneAboveLowest_ / c.partner_centre.z());
      }
      spanWeight_ += c.normal_force;
      spanMoment_ += c.normal_force * x;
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
  advanceStep(ribbon_->sphereCount());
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
  loop.apply(options);
  loop.progress_every = 1024;
  loop.progress_text = [](const BendTestScene& s) {
    const double f = s.samples().empty() ? 0.0 : s.samples().back().force;
    return formatText("d %.3f mm, F %.3f N (peak %.3f), %d bonds broken", 1e3 * s.displacement(), f,
                      s.peakForce(), static_cast<int>(s.ribbon().bonds().broken().size()));
  };
  BendTestResult r = loop.runInto<BendTestResult>(scene, spec.seed, scene.dt());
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

}  // namespace rm
