#include "bonded_mill/bonded_mill.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "bonded_mill/bonded_mill_report.hpp"
#include "common/mill_fault.hpp"
#include "core/config.hpp"
#include "engine/body_state.hpp"
#include "engine/world_health.hpp"
#include "pipeline/fragment_shape.hpp"
#include "pipeline/stage_data.hpp"
#include "run/scene_report.hpp"

namespace rm {

namespace {

double highestSphereTop(const BondedRibbon& r) {
  double top = -1e9;
  for (int i = 0; i < r.sphereCount(); ++i) top = std::max(top, r.position(i).z());
  return top + r.spec().sphere_radius;
}

}  // namespace

BondedMillScene::BondedMillScene(const BondedMillSpec& spec)
    : spec_(spec),
      ribbonSpec_(spec.resolvedRibbon()),
      bondSpec_(spec.resolvedBond()),
      millSpec_(spec.mill),
      barProbe_(mill_tag::bar, {kBondedSphereTag}, spec.mill.bar_count) {
  spec.validateSetup();
  millSpec_.initial_phase_deg = spec.drawnInitialPhaseDeg();
  dt_ = spec.timeStep();
  SolverSpec solver = spec.solver;
  solver.time_step = dt_;
  // Exact-AABB sweep and prune over a cube holding the mill, the release height and the
  // casing (the default broadphase pairs every two spheres within 5 cm; physics_world.hpp).
  // Half extent 0.5 m: 15 um quantisation, under 1 % of a B sphere.
  const double R = spec.mill.troughRadius();
  solver.broadphase_half_extent =
      std::max({0.5, 0.6 * spec.mill.length(), 2 * R + ribbonSpec_.length + 0.1,
                spec.casing.enabled ? spec.casing.roof_height + spec.casing.thickness : 0.0});
  // AABBs of the current poses: no CCD here, and the pose prediction that swept AABBs need
  // costs two orientation integrations per sphere and step (physics_world.hpp), 8 % of a step
  // with eight ribbons in the mill.
  solver.swept_aabbs = false;
  solver.series_integration = true;
  world_ = std::make_unique<PhysicsWorld>(spec.contact, solver);
  threads_ = world_->threads();
  mill_ = std::make_unique<Mill>(millSpec_, *world_, 0.0);
  if (spec.solver.contact_model == ContactModel::Hertz) {
    // Hertz contacts: the bars on their own capsule law (the world's Hertz contacts see them
    // as Bullet's capsules, which the soft contacts filter out), the rest in the world's.
    // The bars as mill.cpp makes them: capsules along the axis stopping one bar radius short
    // of each end wall, turning rigidly with the rotor about the mill axis.
    const MillSpec m = millSpec_;
    softBars_ = std::make_unique<SoftCapsuleContacts>(
        *world_, mill_->bars(), Material::Steel, [m](int i, double t) {
          CapsuleState s;
          std::tie(s.a, s.b) = m.barAxis(i, t);
          s.radius = m.bar_radius;
          s.angular_velocity = Eigen::Vector3d(m.angularSpeed(), 0, 0);
          return s;
        });
  }
  buildCasing();
  releaseZ_ = spec.releaseLowest();
  bars_.assign(spec.mill.bar_count, {});
}

BondedMillScene::~BondedMillScene() {
  softBars_.reset();
  ribbons_.clear();  // bodies and bonds leave before the world
}

void BondedMillScene::releaseWhenDue() {
  const int n = releasedCount();
  if (n >= spec_.release.ribbon_count) return;
  if (n > 0 && highestSphereTop(*ribbons_.back()) > releaseZ_ - spec_.release.spacing) return;
  // Due: the drawn wait runs from the first step the ribbon before was clear, and the
  // ribbon goes only when that one is still clear (one bounced back up stays in the way).
  if (dueSince_ < 0) dueSince_ = time_;
  const ReleaseDraw draw = spec_.drawRelease(n);
  if (time_ < dueSince_ + draw.delay - 0.5 * dt_) return;
  dueSince_ = -1;
  draws_.push_back(draw);
  const Eigen::Isometry3d pose = releasePose(ribbonSpec_, draw, releaseZ_);
  // Each ribbon its own strength draws, fixed by the run's seed.
  const std::uint64_t seed = spec_.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(n);
  ribbons_.push_back(
      std::make_unique<BondedRibbon>(*world_, ribbonSpec_, bondSpec_, pose, seed,
                                     Eigen::Vector3d(0, 0, -spec_.release.initial_speed)));
  releaseTimes_.push_back(time_);
  exited_.emplace_back(ribbons_.back()->sphereCount(), 0);
  if (softBars_) {
    const BondedRibbon& r = *ribbons_.back();
    for (int i = 0; i < r.sphereCount(); ++i) {
      softBars_->addSphere(r.sphere(i), ribbonSpec_.sphere_radius, Material::Ribbon);
    }
  }
  fragmentCache_.emplace_back();
  // The audit's books: the ribbon's energy, and as scale its potential above the lowest a
  // sphere centre can be (on the trough bottom, z = -R + r) plus its kinetic energy.
  {
    const BondedRibbon& r = *ribbons_.back();
    double e = 0, scale = 0;
    const double lowest = -spec_.mill.troughRadius() + ribbonSpec_.sphere_radius;
    for (int i = 0; i < r.sphereCount(); ++i) {
      e += mechanicalEnergy(r.sphere(i));
      const BodyState b = bodyState(r.sphere(i));
      scale += ribbonSpec_.sphereMass() *
               (9.81 * (b.pose.translation().z() - lowest) + 0.5 * b.velocity.squaredNorm());
    }
    audit_.enter(e, scale);
  }
  liveSpheres_ += ribbons_.back()->sphereCount();
  if (n == 0) firstSampleTime_ = time_;
  if (releasedCount() == spec_.release.ribbon_count) endTime_ = time_ + spec_.duration;
}

void BondedMillScene::record(int bar, double force, int contacts) {
  if (!std::isfinite(force)) {
    // A non-finite force means a non-finite state: the step was unstable. The record stops
    // before it (the health check names the body).
    status_ = RunStatus::Unstable;
    statusMessage_ = "non-finite contact force on bar " + std::to_string(bar) +
                     " at t = " + std::to_string(time_) + " s";
    force = 0;
    contacts = 0;
  }
  bars_[bar].push_back(BarSample{static_cast<float>(force), contacts});
}

void BondedMillScene::probeBars() {
  if (ribbons_.empty()) return;
  if (softBars_) {
    // The forces of this step's contacts, computed at its start and applied through it.
    for (int b = 0; b < spec_.mill.bar_count; ++b) {
      const SoftContactReading& c = softBars_->readings()[b];
      record(b, c.force.norm(), c.contacts);
    }
    return;
  }
  barProbe_.measure(*world_);
  for (int b = 0; b < spec_.mill.bar_count; ++b) {
    const ContactReading& c = barProbe_.reading(b);
    record(b, c.force.norm(), c.contacts);
  }
}

void BondedMillScene::sieveThroughTrough() {
  if (!spec_.trough_sieve.enabled) return;
  const double R = spec_.mill.troughRadius();
  const double r = ribbonSpec_.sphere_radius;
  const double halfL = 0.5 * spec_.mill.length();
  const double reach = R - r - spec_.trough_sieve.touch * r;  // centre farther out: touching
  for (int k = 0; k < releasedCount(); ++k) {
    const BondedRibbon& ribbon = *ribbons_[k];
    std::vector<int> touching;
    for (int i = 0; i < ribbon.sphereCount(); ++i) {
      if (exited_[k][i]) continue;
      const Eigen::Vector3d p = ribbon.position(i);
      if (p.z() < 0 && std::fabs(p.x()) < halfL && std::hypot(p.y(), p.z()) > reach) {
        touching.push_back(i);
      }
    }
    if (touching.empty()) continue;
    // Fragments and their sieve sizes change only when a bond breaks: both are cached per
    // ribbon until its broken count changes (the direction search of fragment_shape.hpp costs
    // more than a step for a whole ribbon). A fragment's elastic deformation is ignored.
    FragmentCache& cache = fragmentCache_[k];
    const int broken = static_cast<int>(ribbon.bonds().broken().size());
    if (cache.broken != broken) {
      cache.broken = broken;
      cache.label = fragmentLabels(ribbon.bonds(), ribbon.sphereCount(), &cache.count);
      cache.sieve.assign(cache.count, -1.0);
    }
    for (int i : touching) {
      const int f = cache.label[i];
      if (exited_[k][i] || cache.sieve[f] >= spec_.trough_sieve.aperture) continue;
      std::vector<int> members;
      std::vector<Eigen::Vector3d> centres;
      for (int j = 0; j < ribbon.sphereCount(); ++j) {
        if (cache.label[j] == f) {
          members.push_back(j);
          centres.push_back(ribbon.position(j));
        }
      }
      if (cache.sieve[f] < 0) cache.sieve[f] = fragmentShape(centres, r).sieve_size;
      if (cache.sieve[f] >= spec_.trough_sieve.aperture) continue;
      for (int j : members) {
        audit_.leave(mechanicalEnergy(ribbon.sphere(j)));
        exited_[k][j] = 1;
        world_->freeze(ribbon.sphere(j));
        if (softBars_) softBars_->removeSphere(ribbon.sphere(j));
      }
      liveSpheres_ -= static_cast<int>(members.size());
      exits_.push_back(TroughExit{time_, k, releaseTimes_[k], static_cast<int>(members.size()),
                                  members.size() * ribbonSpec_.sphereMass(), cache.sieve[f]});
    }
  }
}

void BondedMillScene::buildCasing() {
  if (!spec_.casing.enabled) return;
  const double R = spec_.mill.troughRadius();
  const double halfL = 0.5 * spec_.mill.length();
  const double t = spec_.casing.thickness;
  const double roof = spec_.casing.roof_height;
  const double sideTop = 2 * R;        // m, top of the mill's side walls (mill.cpp)
  const double endTop = 2 * R + 0.02;  // m, top of the mill's 20 mm thick end walls
  // Each wall starts where the mill's wall below it stops (no overlapping faces: a sphere at
  // the seam meets two coplanar faces, one each) and reaches the roof's underside. Margins
  // lie inside the boxes, 0.1 mm as the mill's walls'.
  auto add = [this](const Eigen::Vector3d& half, const Eigen::Vector3d& centre, int index) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = centre;
    world_->addStatic(world_->boxShape(half, 1e-4), pose,
                      BodyInfo{nullptr, Material::Steel, kCasingTag, index});
  };
  for (int s : {-1, 1}) {
    // End walls at x = +-L/2, across the side walls' full width.
    add(Eigen::Vector3d(0.5 * t, R + t, 0.5 * (roof - endTop)),
        Eigen::Vector3d(s * (halfL + 0.5 * t), 0, 0.5 * (roof + endTop)), 0);
    // Side walls at y = +-R, along the end walls' full length.
    add(Eigen::Vector3d(halfL + t, 0.5 * t, 0.5 * (roof - sideTop)),
        Eigen::Vector3d(0, s * (R + 0.5 * t), 0.5 * (roof + sideTop)), 1);
  }
  // The roof over all of it.
  add(Eigen::Vector3d(halfL + t, R + t, 0.5 * t), Eigen::Vector3d(0, 0, roof + 0.5 * t), 2);
}

void BondedMillScene::checkHealth() {
  if (done()) return;  // the energy audit (or a non-finite force) already said why
  const double R = spec_.mill.troughRadius();
  const double halfL = 0.5 * spec_.mill.length();
  const double m = spec_.escape_margin;
  // Inside the casing, or without one inside the mill's walls and below a ceiling well above
  // the release height. A sphere beyond it has passed through a wall: a true instability.
  const double top =
      spec_.casing.enabled ? spec_.casing.roof_height : releaseZ_ + ribbonSpec_.length + 0.5;
  const Eigen::AlignedBox3d inside(Eigen::Vector3d(-halfL - m, -R - m, -R - m),
                                   Eigen::Vector3d(halfL + m, R + m, top + m));
  const auto fault = findUnhealthyBody(*world_, inside);
  if (!fault) return;
  status_ = RunStatus::Unstable;
  statusMessage_ =
      millFaultMessage("a ribbon sphere (" + std::to_string(fault->index) + ")", *fault, time_);
}

void BondedMillScene::auditEnergy() {
  if (softBars_) {
    audit_.addWork(softBars_->work() - softWork_, softBars_->grossWork() - softGross_);
    softWork_ = softBars_->work();
    softGross_ = softBars_->grossWork();
  } else {
    audit_.addWork(rigidWork_.net, rigidWork_.gross);
    rigidWork_ = ContactWork();
  }
  const BondTally bonds = tallyBonds(ribbons_);
  // Bonds and the elastic energy held in the world's Hertz contacts (0 for rigid). The soft
  // bars' springs are not in it (SoftCapsuleContacts does not report theirs): during a bar
  // contact the audit sees less energy than there is, never more.
  const auto excess = audit_.afterStep(*world_, bonds.energy + world_->contactEnergy());
  if (!excess) return;
  char buf[800];
  std::snprintf(buf, sizeof buf,
                "energy audit: at t = %.4f s the ribbons' energy (kinetic + potential + bonds, "
                "live and broken) exceeded what they were given (their energy at release and "
                "the bars' work) by %.3g J, %.0f %% of the run's energy scale %.3g J "
                "(tolerance %.0f %%), with %d of %d bonds broken: the bonds' explicit "
                "integration is unstable at this time step and made energy. Lower "
                "solver.time_step_factor (now "
                "%.3g) or solver.time_step (step %.3g s)",
                time_, excess->excess, 100 * excess->fraction(), excess->scale,
                100 * kEnergyTolerance, bonds.broken, bonds.total, spec_.time_step_factor, dt_);
  status_ = RunStatus::Unstable;
  statusMessage_ = buf;
}

void BondedMillScene::throwRibbon(int k, const Eigen::Vector3d& velocity) {
  const BondedRibbon& r = *ribbons_[k];
  double before = 0, after = 0;
  for (int i = 0; i < r.sphereCount(); ++i) {
    before += mechanicalEnergy(r.sphere(i));
    setBodyVelocity(r.sphere(i), velocity);
    after += mechanicalEnergy(r.sphere(i));
  }
  audit_.addWork(after - before, std::fabs(after - before));
}

void BondedMillScene::trackHeight() {
  const double r = ribbonSpec_.sphere_radius;
  double top = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < releasedCount(); ++k) {
    const BondedRibbon& ribbon = *ribbons_[k];
    for (int i = 0; i < ribbon.sphereCount(); ++i) {
      if (!exited_[k][i]) top = std::max(top, ribbon.position(i).z() + r);
    }
  }
  highestTop_ = std::max(highestTop_, top);
  if (top > 2 * spec_.mill.troughRadius()) ++stepsAboveWalls_;
}

void BondedMillScene::step() {
  if (done()) return;
  releaseWhenDue();
  mill_->driveBars(time_);
  // The energy audit runs with the health check, every tenth step, around the step.
  const bool audit = steps_ % 10 == 0 && !ribbons_.empty();
  if (audit) audit_.beforeStep(*world_);
  world_->step();  // the bond kernel's pass runs as its pre-step hook
  if (!softBars_) {
    // Rigid bars: their contacts' work, from this step's manifolds (gone after the next).
    const ContactWork w = kinematicContactWork(*world_);
    rigidWork_.net += w.net;
    rigidWork_.gross += w.gross;
  }
  if (audit) auditEnergy();
  advanceStep(liveSpheres_);
  for (auto& r : ribbons_) r->bonds().checkBreakage(time_);
  probeBars();
  sieveThroughTrough();
  // The health check reads every sphere's state (2 % of a step with eight ribbons): every
  // tenth step and the last, so an unstable run is stopped at most 10 steps (50 us) after it
  // went wrong. A non-finite bar force stops the record at once (record()).
  const bool last = endTime_ >= 0 && time_ >= endTime_ - 0.5 * dt_;
  if (steps_ % 10 == 0 || last) checkHealth();
  trackHeight();
  if (status_ == RunStatus::Running && last) status_ = RunStatus::Finished;
}

std::vector<RibbonFragment> BondedMillScene::fragments() const {
  std::vector<RibbonFragment> all;
  for (int k = 0; k < releasedCount(); ++k) {
    for (RibbonFragment& f : ribbonFragments(*ribbons_[k], k)) all.push_back(std::move(f));
  }
  return all;
}

BondedMillResult runBondedMill(const BondedMillSpec& spec, const BondedMillRunOptions& options) {
  BondedMillScene scene(spec);
  RunLoop<BondedMillScene> loop;
  loop.label = "bonded_mill";
  loop.end_time = spec.plannedEndTime();
  loop.known_end = [](const BondedMillScene& s) { return s.endTime(); };
  loop.apply(options);
  loop.progress_text = [](const BondedMillScene& s) {
    int broken = 0;
    for (int k = 0; k < s.releasedCount(); ++k) {
      broken += static_cast<int>(s.ribbon(k).bonds().broken().size());
    }
    return formatText("%d ribbons in, %d bonds broken", s.releasedCount(), broken);
  };
  BondedMillResult r = loop.runInto<BondedMillResult>(scene, spec.seed, scene.dt());
  r.threads = scene.threads();
  r.rules = spec.eventRules();

  // Events per bar: from the first release on, one sample per step, read at every reported
  // save interval; Table 8's are those at run.sample_interval. An event still open at the end
  // is kept in the CSV as truncated and left out of the statistics.
  std::vector<std::vector<BarContactSample>> bars(scene.barSamples().size());
  for (std::size_t b = 0; b < bars.size(); ++b) {
    const auto& src = scene.barSamples()[b];
    bars[b].reserve(src.size());
    for (std::size_t i = 0; i < src.size(); ++i) {
      bars[b].push_back(BarContactSample{scene.firstSampleTime() + (i + 1) * scene.dt(),
                                         src[i].force, src[i].contacts});
    }
  }
  const std::vector<double> intervals = spec.reportedSampleIntervals();
  std::vector<std::vector<ShearEvent>> eventsAt;
  r.sampled = sampledEventStats(bars, r.rules, intervals, &eventsAt);
  const std::size_t table8 =
      std::find(intervals.begin(), intervals.end(), spec.sample_interval) - intervals.begin();
  r.events = eventsAt[table8];
  r.stats = r.sampled[table8].all;
  if (spec.sample_interval > r.rules.time_step) r.rules.time_step = spec.sample_interval;
  // Each complete event's history, from the record its event was found in.
  std::vector<std::vector<BarContactSample>> saved;
  if (spec.sample_interval > scene.dt()) {
    for (const auto& record : bars) {
      saved.push_back(sampleRecord(record, scene.dt(), spec.sample_interval));
    }
  }
  const auto& recordOf = saved.empty() ? bars : saved;
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    const ShearEvent& e = r.events[k];
    if (!e.truncated) {
      r.histories.push_back(
          shearEventHistory(recordOf[e.bar], e, static_cast<int>(k) + 1, r.rules));
    }
  }
  if (r.status == RunStatus::Finished && r.stats.events == 0) {
    r.message = "no shearing event: no bar had a complete contact with a ribbon sphere (" +
                std::to_string(r.stats.truncated) +
                " still open at the end), so Table 8's stress, t_shear and strain are null in "
                "summary.json and empty in mill_conditions.csv; run longer (run.duration) or "
                "with more ribbons";
  }
  std::vector<double> gaps;
  for (int k : {0, 1, 2, 5, 10}) gaps.push_back(k * scene.dt());
  r.sensitivity = eventSensitivity(bars, spec.eventRules(), gaps);  // on every step

  r.initial_phase_deg = scene.initialPhaseDeg();
  for (int k = 0; k < scene.releasedCount(); ++k) {
    r.draws.push_back(scene.releaseDraw(k));
    r.release_times.push_back(scene.releaseTime(k));
  }
  r.fragments = scene.fragments();
  r.exits = scene.troughExits();
  r.series_csv = barSeriesCsv(scene);
  r.ribbons_released = scene.releasedCount();
  r.last_release = scene.lastReleaseTime();
  r.highest_sphere_top = scene.highestTopReached();
  r.energy_excess = scene.energyExcess();
  r.steps_above_mill_walls = scene.stepsAboveMillWalls();
  for (int k = 0; k < scene.releasedCount(); ++k) {
    const BondedRibbon& rb = scene.ribbon(k);
    r.spheres += rb.sphereCount();
    r.bonds_total += rb.bonds().size();
    r.bonds_broken += static_cast<int>(rb.bonds().broken().size());
    for (const BrokenBond& b : rb.bonds().broken()) ++r.broken_by_mode[static_cast<int>(b.mode)];
    r.total_mass += rb.sphereCount() * rb.spec().sphereMass();
  }
  for (const RibbonFragment& f : r.fragments) r.fragment_mass += f.mass;
  return r;
}

}  // namespace rm
