#include "clumped_mill/clumped_mill.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "clumped_mill/kinematic_first_impact.hpp"
#include "common/mill_fault.hpp"
#include "core/stats.hpp"
#include "engine/body_state.hpp"
#include "engine/world_health.hpp"
#include "run/run_clock.hpp"
#include "run/run_io.hpp"
#include "run/run_loop.hpp"

namespace rm {

ClumpedMillSummary summarize(const std::vector<FirstImpact>& impacts) {
  ClumpedMillSummary s;
  std::vector<double> top, bottom;
  for (const auto& r : impacts) {
    ++s.n_released;
    if (!r.hit) {
      ++s.n_missed;
      continue;
    }
    ++s.n_hit;
    (r.zone == Zone::Top ? top : bottom).push_back(r.speed);
    switch (r.partner) {
      case Partner::Bar:
        ++s.n_bar;
        break;
      case Partner::Trough:
        ++s.n_trough;
        break;
      case Partner::EndWall:
      case Partner::SideWall:
        ++s.n_wall;
        break;
      case Partner::Ribbon:
        ++s.n_ribbon;
        break;
      case Partner::None:
        break;
    }
  }
  s.n_top = static_cast<int>(top.size());
  s.n_bottom = static_cast<int>(bottom.size());
  const Proportion p = proportion(s.n_top, s.n_hit);
  s.top_fraction = p.value;
  s.top_fraction_se = p.standard_error;
  s.mean_top_speed = mean(top);
  s.sd_top_speed = sampleSd(top);
  s.mean_bottom_speed = mean(bottom);
  s.sd_bottom_speed = sampleSd(bottom);
  return s;
}

ClumpedMillScene::ClumpedMillScene(const ClumpedMillSpec& spec) : spec_(spec) {
  spec.validate();
  clump_ = std::make_unique<ClumpTemplate>(spec.resolvedRibbon());
  world_ = std::make_unique<PhysicsWorld>(spec.contact, spec.solver);
  dt_ = world_->timeStep();
  threads_ = world_->threads();
  mill_ = std::make_unique<Mill>(spec.mill, *world_, 0.0);
  releases_ = planReleases(spec.feeder, spec.mill, clump_->spec(), spec.seed);
  awaitingImpact_.assign(releases_.size(), 0);
  impacts_.reserve(releases_.size());
  endTime_ = std::max(spec.min_duration,
                      releases_.empty() ? 0.0 : releases_.back().time + spec.follow_time);
}

ClumpedMillScene::~ClumpedMillScene() {
  for (auto& l : live_) world_->removeBody(l.body);
}

void ClumpedMillScene::releaseDueRibbons() {
  // A ribbon due within this step is created at the step's start, where it is at its release
  // pose; the record keeps the actual creation time (at most one step after the plan).
  const double dt = world_->timeStep();
  while (nextRelease_ < releases_.size() && releases_[nextRelease_].time < time_ + 0.5 * dt) {
    RibbonRelease& r = releases_[nextRelease_++];
    r.time = time_;
    const MassProperties& mp = clump_->massProperties();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the body (principal) frame
    pose.linear() = r.orientation * clump_->ribbonFromBody();
    pose.translation() = r.centre + r.orientation * mp.centre;
    Body* body = world_->addDynamic(
        clump_->shape(), mp.mass, mp.principal_moments, pose,
        BodyInfo{nullptr, Material::Ribbon, kClumpTag, r.index, clump_->spec().sphere_radius},
        r.velocity);
    live_.push_back(Live{r.index, body});
    awaitingImpact_[r.index] = 1;
    FirstImpact rec;
    rec.ribbon = r.index;
    rec.release_time = r.time;
    rec.release_y = r.centre.y();
    rec.yaw_deg = r.yaw_deg;
    impacts_.push_back(rec);
  }
}

void ClumpedMillScene::probeFirstImpacts(const std::vector<Eigen::Vector3d>& preStepVelocity) {
  // The velocity "just before the contact" is the one the ribbon had entering this step:
  // contacts are generated at touching (no speculative margin, see physics_world.cpp), so the
  // step that first applies a contact impulse starts from the free-fall velocity.
  const auto hits = scanRibbonContacts(*world_, awaitingImpact_);
  for (const auto& h : hits) {
    FirstImpact& rec = impacts_[h.ribbon];
    rec.hit = true;
    rec.time = time_;
    rec.partner = h.partner;
    rec.partner_index = h.partner_index;
    rec.point = h.point;
    rec.zone = h.point.z() > 0.0 ? Zone::Top : Zone::Bottom;
    for (std::size_t k = 0; k < live_.size(); ++k) {
      if (live_[k].id == h.ribbon) rec.velocity = preStepVelocity[k];
    }
    rec.speed = rec.velocity.norm();
    rec.partner_speed = h.partner_velocity.norm();
    awaitingImpact_[h.ribbon] = 0;
  }
}

void ClumpedMillScene::retireRibbons() {
  for (auto& l : live_) {
    const int id = l.id;
    if (awaitingImpact_[id] && time_ - impacts_[id].release_time > spec_.follow_time) {
      awaitingImpact_[id] = 0;  // a miss: recorded with hit = false
    }
    const bool remove = spec_.mode == ImpactMode::FirstImpact && !awaitingImpact_[id];
    if (remove) {
      world_->removeBody(l.body);
      l.body = nullptr;
    }
  }
  std::erase_if(live_, [](const Live& l) { return l.body == nullptr; });
}

void ClumpedMillScene::checkHealth() {
  // Inside the mill: within the end walls and side walls (plus the escape margin), above the
  // trough bottom, and below 0.5 m over the top of the inlet chute (2R) or over a ribbon's
  // centre at its release, whichever is higher.
  const double R = spec_.mill.troughRadius();
  const double halfL = 0.5 * spec_.mill.length();
  const double m = spec_.escape_margin;
  const double release =
      R + spec_.feeder.clearance + 0.5 * clump_->spec().gridLength();  // a ribbon's centre
  const Eigen::AlignedBox3d inside(
      Eigen::Vector3d(-halfL - m, -R - m, -R - m),
      Eigen::Vector3d(halfL + m, R + m, std::max(2.0 * R, release) + 0.5));
  const auto fault = findUnhealthyBody(*world_, inside);
  if (!fault) return;
  status_ = RunStatus::Unstable;
  statusMessage_ = millFaultMessage("ribbon " + std::to_string(fault->index), *fault, time_);
}

bool ClumpedMillScene::skipIdleTime() {
  if (spec_.mode != ImpactMode::FirstImpact || !live_.empty() || done()) return false;
  if (nextRelease_ >= releases_.size()) return false;
  const double next = releases_[nextRelease_].time;
  if (next <= time_) return false;
  time_ = next;
  mill_->placeBars(time_, world_->timeStep());
  return true;
}

void ClumpedMillScene::step() {
  if (done()) return;
  releaseDueRibbons();
  mill_->driveBars(time_);

  std::vector<Eigen::Vector3d> preStepVelocity(live_.size());
  for (std::size_t k = 0; k < live_.size(); ++k) {
    preStepVelocity[k] = bodyState(live_[k].body).velocity;
  }
  world_->step();
  advanceStep(static_cast<long long>(live_.size() * clump_->bodyFrameCentres().size()));

  probeFirstImpacts(preStepVelocity);
  retireRibbons();
  checkHealth();
  if (status_ == RunStatus::Running && nextRelease_ >= releases_.size()) {
    const bool waiting =
        std::any_of(awaitingImpact_.begin(), awaitingImpact_.end(), [](char c) { return c != 0; });
    if (!waiting && time_ >= spec_.min_duration) status_ = RunStatus::Finished;
  }
}

namespace {
ClumpedMillResult runKinematic(const ClumpedMillSpec& spec, const RunOptions& options) {
  const CostClock cost;
  KinematicOptions ko;
  ko.follow_time = spec.follow_time;
  const RibbonSpec ribbon = spec.resolvedRibbon();
  const auto releases = planReleases(spec.feeder, spec.mill, ribbon, spec.seed);
  const double endTime = releases.empty() ? 0.0 : releases.back().time + spec.follow_time;
  Progress progress("clumped_mill", endTime, options.progress);
  ClumpedMillResult r;
  r.status = RunStatus::Finished;
  r.impacts.reserve(releases.size());
  for (const auto& release : releases) {
    if (options.stopOnInterrupt && interruptRequested()) {
      r.status = RunStatus::Running;
      r.message = "interrupted by a signal";
      break;
    }
    r.impacts.push_back(kinematicFirstImpact(spec.mill, ribbon, release, ko));
    progress.update(release.time, std::to_string(r.impacts.size()) + "/" +
                                      std::to_string(releases.size()) + " ribbons");
  }
  r.summary = summarize(r.impacts);
  for (const auto& i : r.impacts) r.simulated_time = std::max(r.simulated_time, i.time);
  r.wall_seconds = progress.wallSeconds();
  r.cpu_seconds = cost.cpuSeconds();
  r.seed = spec.seed;
  progress.finish(r.simulated_time, runStatusName(r.status));
  return r;
}
}  // namespace

ClumpedMillResult runClumpedMill(const ClumpedMillSpec& spec, const RunOptions& options) {
  if (spec.mode == ImpactMode::Kinematic) return runKinematic(spec, options);
  ClumpedMillScene scene(spec);
  RunLoop<ClumpedMillScene> loop;
  loop.label = "clumped_mill";
  loop.end_time = scene.endTime();
  loop.apply(options);
  loop.before_step = [](ClumpedMillScene& s) { s.skipIdleTime(); };
  loop.progress_text = [&spec](const ClumpedMillScene& s) {
    int hit = 0;
    for (const auto& r : s.impacts()) hit += r.hit ? 1 : 0;
    return std::to_string(hit) + "/" + std::to_string(spec.feeder.ribbon_count) +
           " first impacts, " + std::to_string(s.liveRibbons()) + " ribbons in the mill";
  };
  ClumpedMillResult r = loop.runInto<ClumpedMillResult>(scene, spec.seed, spec.solver.time_step);
  r.impacts = scene.impacts();
  r.summary = summarize(r.impacts);
  return r;
}

}  // namespace rm
