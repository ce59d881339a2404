#include "drop/drop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "engine/body_state.hpp"
#include "engine/world_health.hpp"
#include "pipeline/shearable.hpp"
#include "run/run_loop.hpp"
#include "run/scene_report.hpp"

namespace rm {

namespace {

constexpr double kGravity = 9.81;  // m/s^2, PhysicsWorld's default gravity

}  // namespace

double DropRecord::gravityWork() const {
  return mass * kGravity * (z_before - z_after);
}

DropTestScene::DropTestScene(const DropTestSpec& spec)
    : spec_(spec), ribbonSpec_(spec.resolvedRibbon()), bondSpec_(spec.resolvedBond()) {
  if (ribbonSpec_.spheresLong() < 1 || ribbonSpec_.spheresWide() < 1) {
    throw std::invalid_argument("ribbon.length, ribbon.width: the ribbon has no spheres");
  }
  checkBondBackend(spec.solver.contact_model, bondSpec_.backend);
  dt_ = spec.contactTimeStep();
  startRibbon();
}

DropTestScene::~DropTestScene() {
  ribbon_.reset();  // its bodies and bonds leave the world before the world goes
}

void DropTestScene::startRibbon() {
  ribbon_.reset();
  SolverSpec solver = spec_.solver;
  solver.time_step = dt_;
  // Spheres move up to 10 um a step at 4 m/s; AABBs of the current poses, padded by the
  // contact threshold, miss no pair (physics_world.hpp).
  solver.swept_aabbs = false;
  // The orientation update by its series, as in every bonded scene (physics_world.hpp); a
  // fragment spinning faster than the series' range takes Bullet's own update.
  solver.series_integration = true;
  world_ = std::make_unique<PhysicsWorld>(spec_.contact, solver);
  threads_ = world_->threads();
  BodyInfo steel;
  steel.material = Material::Steel;
  steel.tag = kDropBaseTag;
  steel.index = 0;
  // The floor: a box whose top face is z = 0. Bullet rounds a box's edges by its margin;
  // a small margin keeps the face flat to that.
  Shape* base = world_->boxShape(
      Eigen::Vector3d(spec_.base.half_width, spec_.base.half_width, 0.5 * spec_.base.thickness),
      spec_.base.margin);
  world_->addStatic(
      base, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.5 * spec_.base.thickness)), steel);

  const double angle = spec_.ribbonAngleDeg(current_);
  Eigen::Isometry3d pose = DropTestSpec::ribbonOrientation(angle);
  double lowest = 1e9;
  for (const Eigen::Vector3d& c : ribbonSpec_.centres()) lowest = std::min(lowest, (pose * c).z());
  pose.translation() =
      Eigen::Vector3d(0, 0, -lowest + ribbonSpec_.sphere_radius + spec_.impact.start_gap);
  const std::uint64_t seed = spec_.ribbonSeed(current_);
  ribbon_ = std::make_unique<BondedRibbon>(*world_, ribbonSpec_, bondSpec_, pose, seed,
                                           Eigen::Vector3d(0, 0, -spec_.impact.speed));
  rec_ = DropRecord();
  rec_.ribbon = current_;
  rec_.seed = seed;
  rec_.angle_deg = angle;
  rec_.mass = ribbonSpec_.mass();
  rec_.bonds_total = ribbon_->bonds().size();
  ribbonTime_ = 0;
  impacted_ = false;
  lastKe_ = kineticEnergy();
  lastZ_ = centreHeight();
  lastBreak_ = 0;
  lastBroken_ = 0;
  energy_.clear();
  // The audit's energy scale: the ribbon's kinetic energy and its potential above the lowest
  // its spheres can be (resting on the floor, centres at z = r).
  audit_ = EnergyAudit();
  const double m = ribbonSpec_.sphereMass();
  double above = 0;
  for (int i = 0; i < ribbon_->sphereCount(); ++i) {
    above += m * kGravity * (ribbon_->position(i).z() - ribbonSpec_.sphere_radius);
  }
  audit_.enter(rm::mechanicalEnergy(*world_), kineticEnergy() + above);
  cost_.restart();
}

double DropTestScene::kineticEnergy() const {
  if (!ribbon_) return 0;
  const double m = ribbonSpec_.sphereMass();
  const double r = ribbonSpec_.sphere_radius;
  const double I = 0.4 * m * r * r;  // solid sphere
  double ke = 0;
  for (int i = 0; i < ribbon_->sphereCount(); ++i) {
    const BodyState s = bodyState(ribbon_->sphere(i));
    ke += 0.5 * m * s.velocity.squaredNorm() + 0.5 * I * s.angular_velocity.squaredNorm();
  }
  return ke;
}

double DropTestScene::centreHeight() const {
  if (!ribbon_) return 0;
  double z = 0;
  for (int i = 0; i < ribbon_->sphereCount(); ++i) z += ribbon_->position(i).z();
  return z / ribbon_->sphereCount();
}

double DropTestScene::mechanicalEnergy() const {
  return kineticEnergy() + ribbonSpec_.mass() * kGravity * centreHeight();
}

double DropTestScene::rehitSpeed() const {
  const double r = ribbonSpec_.sphere_radius;
  double v2 = 0;
  for (int i = 0; i < ribbon_->sphereCount(); ++i) {
    const BodyState s = bodyState(ribbon_->sphere(i));
    const double h = std::max(0.0, s.pose.translation().z() - r);
    v2 = std::max(v2, s.velocity.z() * s.velocity.z() + 2 * kGravity * h);
  }
  return std::sqrt(v2);
}

void DropTestScene::detectImpact() {
  // Until the first contact: the energy at the end of each step is the candidate "before".
  baseProbe_.measure(*world_);
  if (baseProbe_.reading(0).contacts > 0) {
    impacted_ = true;
    rec_.impacted = true;
    rec_.impact_time = ribbonTime_;
    rec_.ke_before = lastKe_;
    rec_.z_before = lastZ_;
    lastBreak_ = ribbonTime_;
    return;
  }
  lastKe_ = kineticEnergy();
  lastZ_ = centreHeight();
}

void DropTestScene::checkEnd() {
  const int broken = static_cast<int>(ribbon_->bonds().broken().size());
  if (broken != lastBroken_) {
    lastBroken_ = broken;
    lastBreak_ = ribbonTime_;
  }
  if (!impacted_) {
    // A ribbon that never arrives (a start gap too large for max_time) is a bad setup, not a
    // result.
    if (ribbonTime_ > spec_.max_time + spec_.impact.start_gap / spec_.impact.speed + 1.0) {
      status_ = RunStatus::Unstable;
      statusMessage_ = "ribbon " + std::to_string(current_) + " never touched the base";
    }
    return;
  }
  const double since = ribbonTime_ - rec_.impact_time;
  if (since >= spec_.max_time) {
    finishRibbon(false);
    return;
  }
  // The energy test costs a pass over the spheres: every 16 steps.
  if ((steps_ & 15) != 0) return;
  const double e = mechanicalEnergy();
  energy_.emplace_back(ribbonTime_, e);
  while (energy_.size() > 1 && energy_[1].first <= ribbonTime_ - spec_.quiet_time) {
    energy_.pop_front();
  }
  if (ribbonTime_ - lastBreak_ < spec_.quiet_time) return;
  if (energy_.front().first > ribbonTime_ - spec_.quiet_time) return;  // not a window yet
  if (rehitSpeed() >= spec_.rehit_fraction * spec_.impact.speed) return;
  if (energy_.front().second - e <= spec_.settle_tolerance * rec_.ke_before) finishRibbon(true);
}

void DropTestScene::checkHealth() {
  if (done()) return;  // the energy audit already said why
  // A sphere centre below the base's top face by more than a radius went through the floor,
  // one more than 1 m up was thrown there by an unstable step; one beyond the floor's edge
  // left over it (a fragment thrown sideways farther than base.half_width).
  const double r = ribbonSpec_.sphere_radius;
  const double w = spec_.base.half_width;
  const Eigen::AlignedBox3d region(Eigen::Vector3d(-w, -w, -r), Eigen::Vector3d(w, w, 1.0));
  const auto fault = findUnhealthyBody(*world_, region);
  if (!fault) return;
  status_ = RunStatus::Unstable;
  const Eigen::Vector3d& p = fault->position;
  char where[160];
  std::snprintf(where, sizeof where, " at t = %.3f ms, centre (%.4g, %.4g, %.4g) m",
                1e3 * ribbonTime_, p.x(), p.y(), p.z());
  std::string what, advice;
  if (!fault->finite) {
    what = " has a non-finite state";
    advice = "the step was unstable: lower solver.time_step_factor or solver.time_step";
  } else if (std::fabs(p.x()) > w || std::fabs(p.y()) > w) {
    what = " left over the floor's edge";
    advice = "it was thrown farther than base.half_width = " + std::to_string(w) +
             " m; raise base.half_width";
  } else if (p.z() < -r) {
    what = " went through the floor";
    advice =
        "the step was too large for the impact: lower solver.time_step_factor or "
        "solver.time_step";
  } else {
    what = " was thrown more than 1 m up";
    advice = "the step was unstable: lower solver.time_step_factor or solver.time_step";
  }
  statusMessage_ = "ribbon " + std::to_string(current_) + ": sphere " +
                   std::to_string(fault->index) + what + where + "; " + advice;
}

void DropTestScene::auditEnergy() {
  const BondNetwork& bonds = ribbon_->bonds();
  // Bonds (stored and broken) and the elastic energy held in Hertz contacts (0 for rigid).
  const auto excess = audit_.afterStep(
      *world_, bonds.storedEnergy() + bonds.brokenEnergy() + world_->contactEnergy());
  rec_.energy_excess = audit_.maxFraction();
  if (!excess) return;
  status_ = RunStatus::Unstable;
  const std::string when =
      impacted_ ? "after the first contact at " + std::to_string(1e3 * rec_.impact_time) + " ms"
                : std::string("before touching the base");
  char buf[800];
  std::snprintf(buf, sizeof buf,
                "ribbon %d: energy audit: at t = %.3f ms (%s) its energy (kinetic + potential + "
                "bonds, live and broken) exceeded what it was given by %.3g J, %.0f %% of its "
                "energy scale %.3g J (tolerance %.0f %%), with %d of %d bonds broken: the bonds' "
                "explicit integration is unstable at this time step and made energy. Lower "
                "solver.time_step_factor (now %.3g) or solver.time_step (bond step %.3g s)",
                current_, 1e3 * ribbonTime_, when.c_str(), excess->excess, 100 * excess->fraction(),
                excess->scale, 100 * kEnergyTolerance, static_cast<int>(bonds.broken().size()),
                bonds.size(), spec_.time_step_factor, spec_.timeStep());
  statusMessage_ = buf;
}

void DropTestScene::finishRibbon(bool settled) {
  rec_.settled = settled;
  rec_.end_time = ribbonTime_;
  rec_.ke_after = kineticEnergy();
  rec_.z_after = centreHeight();
  rec_.bonds_broken = static_cast<int>(ribbon_->bonds().broken().size());
  rec_.fragments = ribbonFragments(*ribbon_, current_);
  rec_.wall_seconds = cost_.wallSeconds();
  rec_.cpu_seconds = cost_.cpuSeconds();
  records_.push_back(std::move(rec_));
  ++current_;
  if (current_ >= spec_.ribbons) {
    status_ = RunStatus::Finished;
    const int unsettled = static_cast<int>(std::count_if(
        records_.begin(), records_.end(), [](const DropRecord& d) { return !d.settled; }));
    statusMessage_ = unsettled == 0 ? "every ribbon settled"
                                    : std::to_string(unsettled) +
                                          " ribbon(s) ended at run.max_time before settling";
    ribbon_.reset();
    return;
  }
  startRibbon();
}

void DropTestScene::step() {
  if (done()) return;
  // The energy audit every 16 steps (two passes over the spheres, around the step).
  const bool audit = (steps_ & 15) == 0;
  if (audit) audit_.beforeStep(*world_);
  world_->step();
  if (audit) auditEnergy();
  advanceStep(ribbon_->sphereCount());
  ribbonTime_ += dt_;
  ++rec_.steps;
  rec_.sphere_steps += ribbon_->sphereCount();
  ribbon_->bonds().checkBreakage(ribbonTime_);
  if (!impacted_) detectImpact();
  if ((steps_ & 63) == 0) checkHealth();
  if (done()) return;
  checkEnd();
}

double DropRecord::shearableFraction() const {
  return splitShearable(sieveFragments(fragments)).fraction();
}

DropStats dropStats(const std::vector<DropRecord>& records) {
  DropStats s;
  s.ribbons = static_cast<int>(records.size());
  if (records.empty()) return s;
  double f1 = 0, f2 = 0, e1 = 0, e2 = 0, total = 0, p3 = 0, p1 = 0;
  long long broken = 0, bonds = 0;
  std::vector<Fragment> all;
  std::vector<double> shearable, fragments, angles;  // per ribbon
  for (const DropRecord& d : records) {
    const double n = static_cast<double>(d.fragments.size());
    f1 += n;
    f2 += n * n;
    e1 += d.energyRatio();
    e2 += d.energyRatio() * d.energyRatio();
    double largest = 0;
    for (const RibbonFragment& f : d.fragments) {
      largest = std::max(largest, f.mass);
      total += f.mass;
      if (f.sieve_size < 3.35e-3) p3 += f.mass;
      if (f.sieve_size < 1e-3) p1 += f.mass;
    }
    s.largest_fraction_mean += largest / d.mass;
    broken += d.bonds_broken;
    bonds += d.bonds_total;
    const std::vector<Fragment> sf = sieveFragments(d.fragments);
    all.insert(all.end(), sf.begin(), sf.end());
    shearable.push_back(d.shearableFraction());
    fragments.push_back(n);
    angles.push_back(d.angle_deg);
  }
  s.shearable_per_ribbon = meanInterval95(shearable);
  s.fragments_per_ribbon = meanInterval95(fragments);
  s.angle_deg = meanInterval95(angles);
  const double n = s.ribbons;
  s.fragments_mean = f1 / n;
  s.fragments_sd = n > 1 ? std::sqrt(std::max(0.0, (f2 - f1 * f1 / n) / (n - 1))) : 0.0;
  s.energy_ratio_mean = e1 / n;
  s.energy_ratio_sd = n > 1 ? std::sqrt(std::max(0.0, (e2 - e1 * e1 / n) / (n - 1))) : 0.0;
  s.largest_fraction_mean /= n;
  s.passing_3350 = total > 0 ? p3 / total : 0.0;
  s.passing_1000 = total > 0 ? p1 / total : 0.0;
  s.shearable = splitShearable(all).fraction();
  s.bonds_broken_fraction = bonds > 0 ? static_cast<double>(broken) / bonds : 0.0;
  return s;
}

DropTestResult runDropTest(const DropTestSpec& spec, const DropRunOptions& options) {
  DropTestScene scene(spec);
  RunLoop<DropTestScene> loop;
  loop.label = "drop_test";
  // The latest it can end: every ribbon to run.max_time after touching.
  loop.end_time = spec.ribbons * (spec.max_time + spec.impact.start_gap / spec.impact.speed);
  loop.apply(options);
  loop.progress_every = 1024;
  loop.progress_text = [](const DropTestScene& s) {
    const int broken = s.ribbon() ? static_cast<int>(s.ribbon()->bonds().broken().size()) : 0;
    return formatText("ribbon %d/%d, t %.2f ms, %d bonds broken", s.currentIndex() + 1,
                      s.spec().ribbons, 1e3 * s.ribbonTime(), broken);
  };
  DropTestResult r = loop.runInto<DropTestResult>(scene, spec.seed, scene.dt());
  r.bond_time_step = spec.timeStep();
  r.threads = scene.threads();
  r.records = scene.records();
  r.stats = dropStats(r.records);
  r.spheres = spec.resolvedRibbon().sphereCount();
  return r;
}

}  // namespace rm
