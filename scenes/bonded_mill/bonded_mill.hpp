// Scene 3: the bonded-sphere mill. The stresses and strains the fragments see on the bars
// (paper 2.4, 3.4, Eqs 1, 2, 4, Table 8, Figs 12-14).
//
// Eight bonded ribbons (bend-test cut, calibrated bonds) fall one at a time into the mill of
// Scene 1 with a 1 mm bar-trough gap. Each is released at rest above the mill centre, its
// length inclined release.tilt_deg to the vertical (across the mill, its width along the
// axis), once every sphere of the ribbon before it is below the new ribbon's lowest point:
// the paper made all eight at the start, held in boxes, and removed each box in turn (Fig. 7);
// a held ribbon takes no part in the dynamics, so it is made only when it is let go. The seed
// draws what a real feed varies (release.draws): the rotor's phase at the first release, a
// wait before each later one, the ribbon's offset across and along the mill and its tilt.
//
// Per step, each bar's contact with ribbon spheres is probed (engine/contact_probe.hpp): the
// magnitude F of the total contact force (normal and friction) and the number c of spheres
// touching. Those records give the shearing events and Table 8's columns
// (bonded_mill/shear_events.hpp). Fragments (components of intact bonds) are tracked; with
// mill.trough_sieve on, a fragment smaller than the trough's apertures leaves the mill when it
// touches the trough, which gives a residence-time distribution measured in the mill.
//
// World frame: mill.hpp's (x along the mill axis, z up).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bonded_mill/bonded_mill_spec.hpp"
#include "bonded_mill/shear_events.hpp"
#include "common/ribbon_fragments.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/mill.hpp"
#include "engine/physics_world.hpp"
#include "engine/soft_contacts.hpp"
#include "engine/world_health.hpp"
#include "pipeline/stage_data.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

namespace rm {

// Tag of the casing's bodies (physics_world.hpp); index 0 end walls, 1 side walls, 2 roof.
inline constexpr BodyTag kCasingTag = 10;

// One bar's reading in one step.
struct BarSample {
  float force = 0;  // N, |total contact force| from ribbon spheres
  int contacts = 0;
};

// A fragment that left through the trough (trough sieve on).
struct TroughExit {
  double time = 0;  // s
  int ribbon = -1;
  double release_time = 0;  // s, when its ribbon was let go
  int spheres = 0;
  double mass = 0;        // kg
  double sieve_size = 0;  // m
};

class BondedMillScene : public SceneState {
 public:
  explicit BondedMillScene(const BondedMillSpec& spec);
  ~BondedMillScene();

  // One fixed step: release the next ribbon when due -> drive the bars -> Bullet step and
  // bonds -> probe the bars -> trough sieve -> health check -> end.
  void step();

  const BondedMillSpec& spec() const { return spec_; }
  const RibbonSpec& ribbonSpec() const { return ribbonSpec_; }
  const Mill& mill() const { return *mill_; }
  int releasedCount() const { return static_cast<int>(ribbons_.size()); }
  const BondedRibbon& ribbon(int k) const { return *ribbons_[k]; }
  double releaseTime(int k) const { return releaseTimes_[k]; }
  const ReleaseDraw& releaseDraw(int k) const { return draws_[k]; }
  // deg, the rotor's phase at t = 0 (the first release): drawn (release.draw_phase) or given.
  double initialPhaseDeg() const { return millSpec_.initial_phase_deg; }
  // Whether sphere i of ribbon k has left through the trough.
  bool exited(int k, int i) const { return exited_[k][i] != 0; }
  double lastReleaseTime() const { return releaseTimes_.empty() ? 0.0 : releaseTimes_.back(); }
  // s, when the run ends: the last release plus the duration; -1 before the last release.
  double endTime() const { return endTime_; }
  // Per bar, one sample per step since the first release.
  const std::vector<std::vector<BarSample>>& barSamples() const { return bars_; }
  double firstSampleTime() const { return firstSampleTime_; }
  const std::vector<TroughExit>& troughExits() const { return exits_; }
  // Fragments of every released ribbon now (exited ones included), with shapes.
  std::vector<RibbonFragment> fragments() const;
  int liveSpheres() const { return liveSpheres_; }
  // Whether anything rose above the mill's own walls, where only the casing holds it: the
  // highest sphere top so far (m above the axis; -inf before a release) and the steps that
  // ended with a sphere top above the side walls (2 R).
  double highestTopReached() const { return highestTop_; }
  long long stepsAboveMillWalls() const { return stepsAboveWalls_; }

 private:
  void releaseWhenDue();
  void probeBars();
  void record(int bar, double force, int contacts);
  void sieveThroughTrough();
  void buildCasing();
  void checkHealth();
  void auditEnergy();  // after a step whose start the audit measured
  void trackHeight();

  BondedMillSpec spec_;
  RibbonSpec ribbonSpec_;  // resolved
  BondSpec bondSpec_;      // resolved
  MillSpec millSpec_;      // spec_.mill with the drawn phase
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<Mill> mill_;
  std::vector<std::unique_ptr<BondedRibbon>> ribbons_;
  std::vector<double> releaseTimes_;
  std::vector<ReleaseDraw> draws_;  // of the released ribbons
  double dueSince_ = -1;            // s, when the next ribbon became due (-1: not yet)
  std::vector<std::vector<std::uint8_t>> exited_;  // per ribbon, per sphere
  std::vector<TroughExit> exits_;
  struct FragmentCache {
    int broken = -1;            // the ribbon's broken bonds when the labels were made
    int count = 0;              // fragments
    std::vector<int> label;     // per sphere
    std::vector<double> sieve;  // m per fragment; -1: not computed
  };
  std::vector<FragmentCache> fragmentCache_;       // per ribbon (trough sieve)
  ContactProbe barProbe_;                          // rigid bar contacts (contact.model rigid)
  std::unique_ptr<SoftCapsuleContacts> softBars_;  // Hertz bar contacts
  std::vector<std::vector<BarSample>> bars_;
  double firstSampleTime_ = 0;
  double releaseZ_ = 0;  // m, lowest point of a ribbon at its release
  double endTime_ = -1;  // s, set at the last release
  int liveSpheres_ = 0;
  double highestTop_ = -std::numeric_limits<double>::infinity();
  long long stepsAboveWalls_ = 0;
  EnergyAudit audit_;
  double softWork_ = 0, softGross_ = 0;  // J, the Hertz bars' work already given to the audit
  ContactWork rigidWork_;                // J, the rigid bars' work since the last audit

 public:
  double energyExcess() const { return audit_.maxFraction(); }  // -, largest excess / scale
  // Sets every sphere of ribbon k moving at `velocity` (m/s) without spin (a throw, for
  // tests); the kinetic energy this adds is booked with the energy audit as work done on it.
  void throwRibbon(int k, const Eigen::Vector3d& velocity);
};

// The whole case: the run's record, the events and Table 8's columns.
struct BondedMillResult : RunRecord {
  ShearEventRules rules;
  std::vector<ShearEvent> events;  // every bar's, complete and truncated, at run.sample_interval
  ShearEventStats stats;           // Table 8's columns, of those events
  // The complete ones' histories, sample by sample of the same record (event_histories.csv).
  std::vector<ShearEventHistory> histories;
  // The same statistics at each reported save interval (spec.reportedSampleIntervals()),
  // all events, impacts and sweeps apart.
  std::vector<SampledEventStats> sampled;
  double initial_phase_deg = 0;             // deg, the rotor's at the first release
  std::vector<ReleaseDraw> draws;           // per released ribbon
  std::vector<double> release_times;        // s
  std::vector<SensitivityRow> sensitivity;  // merge gaps 0, 1, 2, 5, 10 steps
  std::vector<RibbonFragment> fragments;    // at the end
  std::vector<TroughExit> exits;
  std::string series_csv;  // per-bar time series (Figs 12-14)
  int ribbons_released = 0;
  int spheres = 0;
  int bonds_total = 0, bonds_broken = 0;
  int broken_by_mode[3] = {0, 0, 0};         // -, by BreakMode: tension, shear, compression
  double total_mass = 0, fragment_mass = 0;  // kg: made, and in the fragments at the end
  double last_release = 0;                   // s
  double highest_sphere_top = 0;             // m above the axis (BondedMillScene)
  long long steps_above_mill_walls = 0;
  double energy_excess = 0;  // -, the energy audit's largest excess / scale (world_health.hpp)
  int threads = 0;           // -, worker threads the world used (solver.threads resolved)
};

using BondedMillRunOptions = SceneRunOptions<BondedMillScene>;
BondedMillResult runBondedMill(const BondedMillSpec& spec, const BondedMillRunOptions& options);

}  // namespace rm
