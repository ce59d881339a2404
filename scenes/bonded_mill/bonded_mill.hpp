// Scene 3: the bonded-sphere mill. The stresses and strains the fragments see on the bars
// (paper 2.4, 3.4, Eqs 1, 2, 4, Table 8, Figs 12-14).
//
// Eight bonded ribbons (bend-test cut, calibrated bonds) fall one at a time into the mill of
// Scene 1 with a 1 mm bar-trough gap. Each is released at rest above the mill centre, its
// length inclined release.tilt_deg to the vertical (across the mill, its width along the
// axis), once every sphere of the ribbon before it is below the new ribbon's lowest point:
// the paper made all eight at the start, held in boxes, and removed each box in turn (Fig. 7);
// a held ribbon takes no part in the dynamics, so it is made only when it is let go.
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

#include <nlohmann/json_fwd.hpp>

#include "bonded_mill/shear_events.hpp"
#include "common/contact_solver.hpp"
#include "common/formula_bond.hpp"
#include "common/ribbon_fragments.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/formula.hpp"
#include "engine/materials.hpp"
#include "engine/mill.hpp"
#include "engine/physics_world.hpp"
#include "engine/ribbon.hpp"
#include "engine/soft_contacts.hpp"
#include "engine/world_health.hpp"
#include "pipeline/stage_data.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

namespace rm {

class ParamSet;

struct BondedReleaseSpec {
  int ribbon_count = 8;        // - (paper 2.4: eight per simulation)
  double tilt_deg = 30.0;      // deg, ribbon length from the vertical (paper 2.4: 30)
  double clearance = 2e-3;     // m, a new ribbon's lowest point above the top of the mill
  double initial_speed = 0.0;  // m/s, downward; 0: at rest, as when the paper's box is removed
  double spacing = 2e-3;       // m: the next ribbon is let go once every sphere of the one
                               // before is this far below the new ribbon's lowest point
};

// The trough as a sieve (beyond the paper, whose trough is solid).
struct TroughSieveSpec {
  bool enabled = false;    // true: fragments below the aperture leave through the trough
  double aperture = 3e-3;  // m, square hole side of the trough mesh
  double touch = 0.05;     // -, a sphere within this fraction of its radius of the trough
                           // surface is touching it
};

// The mill's casing (beyond the paper, whose model mill is open above its side walls; the real
// mill is closed). Static steel boxes, met by ribbon spheres through Bullet's contacts with
// Table 3's ribbon-steel pair, as the trough and the mill's walls are: the mill's end walls
// carried up from their top (2 R + thickness) and its side walls from theirs (2 R) to the
// roof, and a roof over the whole mill. The mill's own bodies (engine/mill.hpp) are unchanged.
struct CasingSpec {
  bool enabled = true;        // false: the mill is open above its walls (the earlier model)
  double roof_height = 0.45;  // m, underside of the roof above the mill axis; must clear the
                              // mill's end walls (2 R + 20 mm, 0.392 m) and the top of a
                              // ribbon at its release (A: 0.232 m for 50 mm, 0.276 m for 100 mm)
  double thickness = 0.02;    // m, of each casing wall and the roof (the mill's walls': 20 mm)
};

// Tag of the casing's bodies (physics_world.hpp); index 0 end walls, 1 side walls, 2 roof.
inline constexpr BodyTag kCasingTag = 10;

struct BondedMillSpec {
  Formula formula = Formula::A;  // the ribbon and bond the fields below leave unset
                                 // (A: r 0.9 mm, 50 x 20 mm, 4000 kg/m^3, E 60 MPa, 2.9 MPa;
                                 //  B: r 0.45 mm, 50 x 26 mm, 7000 kg/m^3, E 300 MPa, 4.5 MPa)
  RibbonOverrides ribbon;        // each unset field: the formula's (formulaRibbon)
  BondSpec bond;                 // its modulus and strengths are not read: bond_overrides
  BondOverrides bond_overrides;  // unset: the formula's calibrated bond
  MillSpec mill{.bar_trough_gap = 1e-3};  // 1 mm bar-trough gap (paper 2.4)
  BondedReleaseSpec release;
  TroughSieveSpec trough_sieve;
  CasingSpec casing;
  InteractionSpec contact;  // Table 3
  // contact.model, the law of every contact. Hertz (default): explicit Hertz-Mindlin with
  // Tsuji damping, EDEM's law, physical contact durations and forces independent of dt; the
  // bars on their own capsule contacts (engine/soft_contacts.hpp), every other contact (trough,
  // walls, casing, sphere pairs) in the world's. Rigid: Bullet's impulse contacts everywhere,
  // bars included (F = impulse / dt, an impact lasts a step or two). solver.threads; time_step
  // 0: automatic (timeStep()).
  SolverSpec solver{.time_step = 0.0, .iterations = 10, .contact_model = ContactModel::Hertz};
  double time_step_factor = 0.4;  // -, automatic dt = factor * the governing limit (stepLimits:
                                  // sqrt(m / k_n), with Hertz contacts also the Rayleigh time
                                  // step; see timeStep()); the bonds are stable below 0.60
                                  // (bond.hpp), so at most 0.40 is allowed (margin 1.5)
  double duration = 2.0;          // s simulated after the last release
  double merge_gap = 0.0;         // s, contact runs this close on a bar are one event (0: none)
  double cell_height = 0.9e-3;    // m, h of Eq. 4 (the paper's theta follow from h = 0.9 mm)
  double series_interval = 1e-3;  // s, per-bar time series: one row per bar per interval
  double escape_margin = 0.05;    // m: a sphere this far outside the casing (or, without
                                  // one, the mill's walls) has escaped
  std::uint64_t seed = 1;         // bond strength draws (ribbon k uses seed + k)

  // Stable explicit step for the bonds (scenes/bend/bend.hpp explains the limit: a three-row strip
  // is stable up to factor 0.6 and fails at 0.7). 0.4 keeps a margin of 1.5 for the many
  // contacts of a ribbon in the mill. test_bonded_mill_paper checks that one impact on a bar
  // converges as it is halved twice; the README gives case 1's statistics at half the step
  // beside their scatter between runs that differ by rounding only. A: 4.8 us, B: 1.4 us.
  // With Hertz contacts the factor multiplies the smaller of sqrt(m / k_n) and the ribbon
  // sphere's Rayleigh time step; for the formulas the bond's governs (A: 12.0 us against
  // 19.5 us, B: 3.55 us against 12.9 us; common/contact_solver.hpp).
  double autoTimeStep() const;
  TimeStepLimits stepLimits() const;
  double timeStep() const { return solver.time_step > 0 ? solver.time_step : autoTimeStep(); }
  // Seconds, an estimate of the run's length for the time-left display until the last
  // release fixes it: the releases (each ribbon falls its own height plus the spacing from
  // rest) plus the duration. A ribbon that lingers high (on a bar) delays the next release.
  double plannedEndTime() const;
  ShearEventRules eventRules() const;
  // m above the mill axis: a ribbon's lowest point at its release, and its highest.
  double releaseLowest() const { return mill.troughRadius() + release.clearance; }
  double releaseHighest() const;
  // The bend-test cut of the formula (paper 2.4: ribbons made as for the bend test).
  static RibbonSpec formulaRibbon(Formula which);
  RibbonSpec resolvedRibbon() const { return ribbon.over(formulaRibbon(formula)); }
  BondSpec resolvedBond() const { return resolveFormulaBond(bond, bond_overrides, formula); }
  void registerParams(ParamSet& params);
  // Throws std::invalid_argument naming the key when the spec cannot run: validateSetup()
  // and a bond step above the bonds' stable limit over kBondStepMargin (bond.hpp).
  void validate() const;
  // The rules the scene itself needs to be built (every one but the step's stability, which
  // the energy audit watches at run time).
  void validateSetup() const;
};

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

  double dt() const { return dt_; }
  int threads() const { return world_->threads(); }  // -, the world's worker threads
  const BondedMillSpec& spec() const { return spec_; }
  const RibbonSpec& ribbonSpec() const { return ribbonSpec_; }
  const Mill& mill() const { return *mill_; }
  int releasedCount() const { return static_cast<int>(ribbons_.size()); }
  const BondedRibbon& ribbon(int k) const { return *ribbons_[k]; }
  double releaseTime(int k) const { return releaseTimes_[k]; }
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
  double dt_ = 0;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<Mill> mill_;
  std::vector<std::unique_ptr<BondedRibbon>> ribbons_;
  std::vector<double> releaseTimes_;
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
  std::vector<ShearEvent> events;  // every bar's, complete and truncated
  ShearEventStats stats;
  std::vector<SensitivityRow> sensitivity;  // merge gaps 0, 1, 2, 5, 10 steps
  std::vector<RibbonFragment> fragments;    // at the end
  std::vector<TroughExit> exits;
  std::string series_csv;  // per-bar time series (Figs 12-14)
  int ribbons_released = 0;
  int spheres = 0;
  int bonds_total = 0, bonds_broken = 0;
  double total_mass = 0, fragment_mass = 0;  // kg: made, and in the fragments at the end
  double last_release = 0;                   // s
  double highest_sphere_top = 0;             // m above the axis (BondedMillScene)
  long long steps_above_mill_walls = 0;
  double energy_excess = 0;  // -, the energy audit's largest excess / scale (world_health.hpp)
  int threads = 0;           // -, worker threads the world used (solver.threads resolved)
};

using BondedMillRunOptions = SceneRunOptions<BondedMillScene>;
BondedMillResult runBondedMill(const BondedMillSpec& spec, const BondedMillRunOptions& options);

// Per-bar time series: per series_interval and bar, the step of largest F in it with its c
// and sigma (Eq. 1), and the mean F over the interval.
// time_s,bar,max_force_N,contacts_at_max,stress_at_max_Pa,mean_force_N
std::string barSeriesCsv(const BondedMillScene& scene);
// ribbon,release_time_s,exit_time_s,residence_s,spheres,mass_kg,sieve_size_m
std::string troughExitsCsv(const std::vector<TroughExit>& exits);
// condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,t_shear_s,
// strain,shear_angle_deg: the row `predict --conditions` reads.
std::string millConditionsCsv(const BondedMillSpec& spec, const ShearEventStats& stats);
std::string conditionName(const BondedMillSpec& spec);  // e.g. "A_50rpm_50mm"
nlohmann::json bondedMillSummaryJson(const BondedMillSpec& spec, const BondedMillResult& r);
// The paper's Table 8 row for the case (formula, speed and ribbon length), if it has one.
std::optional<MillCondition> paperTable8Row(const BondedMillSpec& spec);

}  // namespace rm
