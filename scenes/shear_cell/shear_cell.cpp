#include "shear_cell/shear_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "engine/body_state.hpp"
#include "engine/world_health.hpp"
#include "run/run_loop.hpp"
#include "run/scene_report.hpp"

namespace rm {

// ---------------------------------------------------------------------------------------------

ShearCellScene::ShearCellScene(const ShearCellSpec& spec) : spec_(spec) {
  spec.validateSetup();
  const std::vector<FeedPiece> feed = spec.feedPieces(&setAsideMass_, &setAsideCount_);
  dt_ = spec.timeStep();
  sphereMassTrue_ = spec.sphereMass();
  SolverSpec solver = spec.solver;
  solver.time_step = dt_;
  // Exact-AABB broadphase over a box holding the cell (physics_world.hpp).
  solver.broadphase_half_extent = spec.cell.outer_radius + 0.02;
  // Nothing moves more than micrometres a step.
  solver.swept_aabbs = false;
  // The orientation update by its series, as in every bonded scene (physics_world.hpp).
  solver.series_integration = true;
  world_ = std::make_unique<PhysicsWorld>(spec.contact, solver,
                                          Eigen::Vector3d(0, 0, -9.81 / spec.mass_scale));
  threads_ = world_->threads();

  // The pieces, laid flat along the median circle from angle 0, a gap between neighbours.
  const double r = spec.sphereRadius();
  const double h = 0.5 * 2 * r * spec.ribbonLayers();  // m, a piece's half thickness
  const double rm = spec.cell.medianRadius();
  const double zc = spec.cell.ridges.height + h + 20e-6;  // 20 um above the base's ridges
  double arc = 0;
  int spheres = 0;
  for (std::size_t k = 0; k < feed.size(); ++k) {
    RibbonSpec rs;
    rs.sphere_radius = r;
    rs.layers = spec.ribbonLayers();
    rs.density = spec.trueDensity() * spec.mass_scale;
    rs.length = feed[k].along * 2 * r;
    rs.width = feed[k].across * 2 * r;
    const double phi = (arc + 0.5 * rs.length) / rm;
    arc += rs.length + spec.feed.gap;
    const Eigen::Vector3d er(std::cos(phi), std::sin(phi), 0), ez = Eigen::Vector3d::UnitZ();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear().col(0) = er;            // ribbon x (width): radial
    pose.linear().col(1) = ez;            // ribbon y (thickness): up
    pose.linear().col(2) = er.cross(ez);  // ribbon z (length): along the circle
    pose.translation() = Eigen::Vector3d(rm * er.x(), rm * er.y(), zc);
    pieces_.push_back(std::make_unique<BondedRibbon>(*world_, rs, spec.resolvedBond(), pose,
                                                     spec.seed * 1000003ull + k));
    retired_.emplace_back(pieces_.back()->sphereCount(), false);
    spheres += pieces_.back()->sphereCount();
  }
  liveSpheres_ = spheres;
  shearedMass_ = spheres * sphereMassTrue_;
  loadArea_ = spec.loadArea();
  lidLoad_ = spec.targetStress() * loadArea_;

  const double lidMass = spec.load.lid_mass_ratio * spheres * sphereMassTrue_ * spec.mass_scale;
  rig_ = std::make_unique<AnnularCellRig>(*world_, spec.cell, kCellBaseTag, kCellLidTag, lidMass,
                                          zc + h + 50e-6);
  const ShearCellSpec* s = &spec_;
  baseMotion_ = std::make_unique<PrescribedMotion>(rig_->base(), [s](double t) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(s->baseAngle(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return pose;
  });
  baseMotion_->place(0.0, dt_);
  initial_ = liveFragments(0);
  // The audit's books: everything at rest, and as scale the energy gravity and the press can
  // release, spheres down to the floor (centres at z = r) and the lid down to the base's ridge
  // tops (where the rig stops it).
  double scale = 0;
  const double g = 9.81 / spec.mass_scale;
  const double m = spec.mass_scale * sphereMassTrue_;
  for (const auto& p : pieces_) {
    for (int i = 0; i < p->sphereCount(); ++i) scale += m * g * (p->position(i).z() - r);
  }
  scale += (rig_->lidMass() * g + pressForce()) * (rig_->lidRidgeTipZ() - spec.cell.ridges.height);
  audit_.enter(
      mechanicalEnergy(*world_) + pressForce() * bodyState(rig_->lid()).pose.translation().z(),
      scale);
}

ShearCellScene::~ShearCellScene() {
  baseMotion_.reset();
  rig_.reset();
  pieces_.clear();  // their bodies and bonds leave the world before the world goes
}

double ShearCellScene::inCellMass() const {
  return liveSpheres_ * sphereMassTrue_;
}

std::vector<CellFragment> ShearCellScene::liveFragments(int event) {
  std::vector<CellFragment> out;
  for (int k = 0; k < pieceCount(); ++k) {
    if (std::all_of(retired_[k].begin(), retired_[k].end(), [](bool b) { return b; })) continue;
    for (const RibbonFragment& f : ribbonFragments(*pieces_[k], k, true)) {
      if (retired_[k][f.sphere_ids.front()]) continue;
      CellFragment c;
      c.event = event;
      c.piece = k;
      c.fragment = f.fragment;
      c.spheres = f.spheres;
      c.mass = f.spheres * sphereMassTrue_;
      c.sieve_size = f.sieve_size;
      c.longest = f.longest;
      out.push_back(c);
    }
  }
  return out;
}

double ShearCellScene::kineticEnergy() const {
  const double m = spec_.mass_scale * sphereMassTrue_;
  const double I = 0.4 * m * spec_.sphereRadius() * spec_.sphereRadius();
  double e = 0;
  for (int k = 0; k < pieceCount(); ++k) {
    for (int i = 0; i < pieces_[k]->sphereCount(); ++i) {
      if (retired_[k][i]) continue;
      const BodyState b = bodyState(pieces_[k]->sphere(i));
      e += 0.5 * m * b.velocity.squaredNorm() + 0.5 * I * b.angular_velocity.squaredNorm();
    }
  }
  return e;
}

void ShearCellScene::driveBase() {
  baseMotion_->drive(time_);
}

double ShearCellScene::pressForce() const {
  // The lid's weight (in the scaled world) plus this push is the load sigma * A (Eq. 3).
  return lidLoad_ - rig_->lidMass() * 9.81 / spec_.mass_scale;
}

void ShearCellScene::pressLid() {
  rig_->pressLid(pressForce());
}

void ShearCellScene::stopLid() {
  // The stop is a constraint from outside the audited system: the energy it changes (the lid
  // lifted against gravity and the press, its downward speed taken) is work done on it.
  const double z0 = bodyState(rig_->lid()).pose.translation().z(), v0 = rig_->lidVelocityZ();
  const bool stopped = rig_->stopLid();
  if (stopped) {
    const double z1 = bodyState(rig_->lid()).pose.translation().z(), v1 = rig_->lidVelocityZ();
    const double w = (rig_->lidMass() * 9.81 / spec_.mass_scale + pressForce()) * (z1 - z0) +
                     0.5 * rig_->lidMass() * (v1 * v1 - v0 * v0);
    audit_.addWork(w, std::fabs(w));
    if (rotating_) ++lidOnBaseSteps_;
  }
}

void ShearCellScene::auditEnergy() {
  const BondTally bonds = tallyBonds(pieces_);
  // Bonds, the press's potential and the elastic energy held in Hertz contacts (0 for rigid).
  const auto excess = audit_.afterStep(
      *world_, bonds.energy + pressForce() * lidZBefore_ + world_->contactEnergy());
  if (!excess) return;
  char buf[800];
  std::snprintf(buf, sizeof buf,
                "energy audit: at t = %.4f s (%s) the fragments' and lid's energy (kinetic + "
                "potential of gravity and the lid's press + bonds, live and broken) exceeded "
                "what they were given (the base's work) by %.3g J, %.0f %% of the run's energy "
                "scale %.3g J (tolerance %.0f %%), with %d of %d bonds broken: the bonds' "
                "explicit integration is unstable at this time step and made energy. Lower "
                "solver.time_step_factor (now %.3g) or solver.time_step (step %.3g s)",
                time_,
                event_ == 0 ? "the lid settling" : ("event " + std::to_string(event_)).c_str(),
                excess->excess, 100 * excess->fraction(), excess->scale, 100 * kEnergyTolerance,
                bonds.broken, bonds.total, spec_.time_step_factor, dt_);
  status_ = RunStatus::Unstable;
  statusMessage_ = buf;
}

void ShearCellScene::measureLoads() {
  lidProbe_.measure(*world_);
  lidForce_ = lidProbe_.reading(0).force.z();
  if (!rotating_) return;
  accLid_ += lidForce_;
}

void ShearCellScene::accumulateEnergy() {
  if (!rotating_) return;
  // The base turned over this step at the rate of its pose change over the step before
  // (prescribed_motion.hpp); the drive delivers minus the contacts' torque on the base.
  const double t = time_ - dt_;
  const double omega = (spec_.baseAngle(t) - spec_.baseAngle(t - dt_)) / dt_;
  accWork_ += -rig_->baseTorqueZ(dt_) * omega * dt_;
  const double e = kineticEnergy();
  accKinetic_ += e;
  maxKinetic_ = std::max(maxKinetic_, e);
  ++accSteps_;
}

static int totalBroken(const std::vector<std::unique_ptr<BondedRibbon>>& pieces) {
  int n = 0;
  for (const auto& p : pieces) n += static_cast<int>(p->bonds().broken().size());
  return n;
}

void ShearCellScene::startEvent() {
  if (event_ == 0) brokenSettling_ = totalBroken(pieces_);
  ++event_;
  eventStart_ = spec_.load.settle_time + (event_ - 1) * spec_.cycleDuration();
  rotating_ = true;
  lidOnBaseSteps_ = 0;
  accLid_ = accKinetic_ = accWork_ = maxKinetic_ = 0;
  accSteps_ = 0;
  lidZ0_ = rig_->lidRidgeTipZ();
  lidV0_ = rig_->lidVelocityZ();
  brokenAtStart_ = totalBroken(pieces_);
  stepsAtStart_ = steps_;
  sphereStepsAtStart_ = sphereSteps_;
  eventCost_.restart();
  pending_ = ShearEventRecord();
  pending_.event = event_;
  pending_.rotation_deg = spec_.rotationPerEvent() * 180 / std::numbers::pi;
  pending_.contents_mass = inCellMass();
}

void ShearCellScene::sieve() {
  ShearEventRecord& e = pending_;
  e.contents = liveFragments(event_);
  e.contents_fragments = static_cast<int>(e.contents.size());
  for (const CellFragment& f : e.contents) {
    if (!(f.sieve_size < spec_.sieve_aperture)) continue;
    // Sieved out: its spheres leave the simulation (engine/annular_cell.hpp).
    for (const RibbonFragment& rf : ribbonFragments(*pieces_[f.piece], f.piece, false)) {
      if (rf.fragment != f.fragment) continue;
      for (int i : rf.sphere_ids) {
        audit_.leave(mechanicalEnergy(pieces_[f.piece]->sphere(i)));
        retireBody(*world_, pieces_[f.piece]->sphere(i));
        retired_[f.piece][i] = true;
        --liveSpheres_;
      }
    }
    passing_.push_back(f);
    e.passing_mass += f.mass;
  }
  passedMass_ += e.passing_mass;
  e.passing_fraction = e.passing_mass / shearedMass_;
  e.cumulative_fraction = passedMass_ / shearedMass_;
  e.bonds_broken = totalBroken(pieces_) - brokenAtStart_;
  e.steps = steps_ - stepsAtStart_;
  e.sphere_steps = sphereSteps_ - sphereStepsAtStart_;
  e.wall_s = eventCost_.wallSeconds();
  e.cpu_s = eventCost_.cpuSeconds();
  events_.push_back(e);
}

void ShearCellScene::advanceSchedule() {
  const double eps = 0.5 * dt_;
  if (event_ == 0) {
    if (time_ >= spec_.load.settle_time - eps) startEvent();
    return;
  }
  if (rotating_ && time_ >= eventStart_ + spec_.motionDuration() - eps) {
    rotating_ = false;
    ShearEventRecord& e = pending_;
    const double n = std::max<long long>(1, accSteps_);
    e.normal_stress = accLid_ / n / loadArea_;
    e.lid_on_base = static_cast<double>(lidOnBaseSteps_) / n;
    e.lid_rise = rig_->lidRidgeTipZ() - lidZ0_;
    e.lid_momentum_bound = rig_->lidMass() * std::fabs(rig_->lidVelocityZ() - lidV0_) / (n * dt_);
    e.work = accWork_;
    e.kinetic_mean = accKinetic_ / n;
    e.kinetic_max = maxKinetic_;
    e.stress_off_target = stressOffTarget(e.normal_stress, spec_.targetStress());
  }
  if (!rotating_ && time_ >= eventStart_ + spec_.cycleDuration() - eps) {
    sieve();
    if (liveSpheres_ == 0) {
      status_ = RunStatus::Finished;
      statusMessage_ = "everything passed the sieve";
    } else if (event_ >= spec_.max_events) {
      status_ = RunStatus::Finished;
      statusMessage_ = "reached run.max_events with mass still on the sieve";
    } else {
      startEvent();
    }
  }
}

void ShearCellScene::checkHealth() {
  if (done() && status_ == RunStatus::Unstable) return;  // the audit already said why
  const double h = spec_.cell.outer_radius + 0.02;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-h, -h, -0.01),
                                Eigen::Vector3d(h, h, spec_.cell.wall_height + 0.02));
  const auto fault = findUnhealthyBody(*world_, box);
  if (!fault) return;
  status_ = RunStatus::Unstable;
  const std::string what = fault->tag == kCellLidTag ? "the lid" : "a sphere";
  const Eigen::Vector3d p = fault->position;
  char where[200];
  std::snprintf(where, sizeof where, " at t = %.4f s, centre (%.4g, %.4g, %.4g) m", time_, p.x(),
                p.y(), p.z());
  statusMessage_ = what + (fault->finite ? " left the cell" : " has a non-finite state") + where +
                   ": the time step was unstable (or the body passed a wall); lower "
                   "solver.time_step_factor or solver.time_step";
}

void ShearCellScene::step() {
  if (done()) return;
  driveBase();
  pressLid();
  // The energy audit every 16 steps, around the step; the base's work every step (from this
  // step's contact manifolds).
  const bool audit = (steps_ & 15) == 0;
  if (audit) {
    audit_.beforeStep(*world_);
    lidZBefore_ = bodyState(rig_->lid()).pose.translation().z();
  }
  world_->step();
  const ContactWork w = kinematicContactWork(*world_);
  audit_.addWork(w.net, w.gross);
  if (audit) auditEnergy();
  advanceStep(liveSpheres_);
  for (auto& p : pieces_) p->bonds().checkBreakage(time_);
  stopLid();
  measureLoads();
  accumulateEnergy();
  advanceSchedule();
  if ((steps_ & 63) == 0 || done()) checkHealth();
}

// ---------------------------------------------------------------------------------------------

ShearCellResult runShearCell(const ShearCellSpec& spec, const ShearCellRunOptions& options) {
  ShearCellScene scene(spec);
  RunLoop<ShearCellScene> loop;
  loop.label = "shear_cell";
  loop.end_time = spec.load.settle_time + spec.max_events * spec.cycleDuration();
  loop.apply(options);
  loop.progress_every = 1024;
  loop.progress_text = [](const ShearCellScene& s) {
    const double cum = s.events().empty() ? 0.0 : s.events().back().cumulative_fraction;
    return formatText("event %d, %.0f %% passed, lid %.1f kPa, %d spheres", s.currentEvent(),
                      100 * cum, 1e-3 * s.lastLidForce() / s.loadArea(), s.liveSpheres());
  };
  ShearCellResult r = loop.runInto<ShearCellResult>(scene, spec.seed, scene.dt());
  r.threads = scene.threads();
  r.events = scene.events();
  r.passing = scene.passing();
  r.initial = scene.initialContents();
  r.sheared_mass = scene.shearedMass();
  r.set_aside_mass = scene.setAsideMass();
  r.set_aside_count = scene.setAsideCount();
  r.pieces = scene.pieceCount();
  for (int k = 0; k < scene.pieceCount(); ++k) r.spheres += scene.piece(k).sphereCount();
  for (const ShearEventRecord& e : r.events) {
    if (r.events_to_pass_all < 0 && e.cumulative_fraction >= 1.0 - 1e-12) {
      r.events_to_pass_all = e.event;
    }
    if (e.work > 0) r.energy_ratio = std::max(r.energy_ratio, e.kinetic_max / e.work);
  }
  r.lid_force = spec.lidForce();
  r.load_area = spec.loadArea();
  r.target_stress = spec.targetStress();
  r.rotation_deg = spec.rotationPerEvent() * 180 / std::numbers::pi;
  r.strain = spec.strainPerEvent();
  // Inertial number of the sheared layer: shear rate (speed / layer thickness 2r) x d x
  // sqrt(scaled density / normal stress); well under 1e-2 is quasi-static for a dense flow.
  const double d = 2 * spec.sphereRadius();
  r.inertial_number =
      spec.load.speed / d * d * std::sqrt(spec.trueDensity() * spec.mass_scale / r.target_stress);
  r.lid_mass = scene.lidMass();
  r.bonds_broken_settling = scene.bondsBrokenSettling();
  for (int k = 0; k < scene.pieceCount(); ++k) {
    r.bonds_broken += static_cast<int>(scene.piece(k).bonds().broken().size());
  }
  r.energy_excess = scene.energyExcess();
  std::string off;
  for (const ShearEventRecord& e : r.events) {
    if (!e.stress_off_target) continue;
    ++r.events_off_target;
    char buf[120];
    std::snprintf(buf, sizeof buf, "%s%d (%.3g kPa)", off.empty() ? "" : ", ", e.event,
                  1e-3 * e.normal_stress);
    off += buf;
  }
  if (r.events_off_target > 0 && r.status != RunStatus::Unstable) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "; event(s) %s: measured lid stress more than %.0f %% from the target %.3g "
                  "kPa, not sheared at the mill's load",
                  off.c_str(), 100 * kStressTolerance, 1e-3 * r.target_stress);
    r.message += buf;
  }
  if (r.bonds_broken_settling > 0 && r.status != RunStatus::Unstable) {
    r.message += "; " + std::to_string(r.bonds_broken_settling) +
                 " bond(s) broke while the lid settled, before event 1 (bonds_broken_settling)";
  }
  return r;
}

std::vector<std::vector<Fragment>> eventContents(const ShearCellResult& r) {
  std::vector<std::vector<Fragment>> out;
  for (const ShearEventRecord& e : r.events) {
    std::vector<Fragment> v;
    for (const CellFragment& f : e.contents) v.push_back(Fragment{f.mass, f.sieve_size, f.longest});
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace rm
