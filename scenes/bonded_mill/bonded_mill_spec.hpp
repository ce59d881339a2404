// The bonded mill's definition (Scene 3, bonded_mill.hpp): the ribbons, their bond, the mill
// with its casing and trough sieve, the releases and the run's length; its keys, its checks, the
// values derived from it (the step limits with the bar-trough pinch, the shearing-event rules,
// the release heights, the condition's name), and the names of the files a run writes. Plain
// data: no Bullet and no world (the chain builds these specs in code).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bonded_mill/shear_events.hpp"
#include "common/contact_solver.hpp"
#include "common/formula_bond.hpp"
#include "engine/bond.hpp"
#include "engine/formula.hpp"
#include "engine/materials.hpp"
#include "engine/mill.hpp"
#include "engine/ribbon.hpp"
#include "engine/solver_spec.hpp"

namespace rm {

class ParamSet;

// The bonded mill's output files and folders, in the run's folder.
inline constexpr const char* kMillBarSeriesFile = "bar_series.csv";  // per bar and interval
inline constexpr const char* kMillEventsFile = "events.csv";         // every shearing event
inline constexpr const char* kMillEventStatisticsFile =
    "event_statistics.csv";  // Table 8's columns per save interval, impacts and sweeps apart
inline constexpr const char* kMillFragmentsFile = "fragments.csv";       // at the end
inline constexpr const char* kMillTroughExitsFile = "trough_exits.csv";  // mill.trough_sieve only
inline constexpr const char* kMillConditionsFile =
    "mill_conditions.csv";  // what predict --conditions reads
inline constexpr const char* kMillEventHistoriesFile =
    "event_histories.csv";  // each complete event's stress and strain, what predict
                            // --event-histories reads
inline constexpr const char* kMillPlotsDir = "plots";  // plot_bonded_mill.py's

// What the seed draws for each run, as a real feed varies (each draw uniform in its band): the
// ensemble whose spread between runs gives Table 8's intervals. The paper's set-up (Fig. 7)
// fixes all of them; its own runs are one member each. The draws come from their own stream
// of run.seed (the bond strengths keep theirs), ribbon k's from its own sub-stream, so adding
// a ribbon leaves the earlier ribbons' draws alone.
struct ReleaseDrawSpec {
  // The rotor's phase at the first release: mill.initial_phase_deg plus a draw in
  // [0, 360 / bar_count) deg, one bar pitch. A feed arrives uncorrelated with the rotor; the
  // pitch is the period of the rotor's geometry.
  bool phase = true;
  // -, in bar-passing intervals 60 / (rpm bar_count) s (0.3 s at 50 rpm): each later ribbon
  // waits a draw in [0, jitter) of them once it is due (release.spacing below the one
  // before), so that it meets the rotor at any phase. 1: the phase at each release is
  // uniform; it adds half an interval per ribbon on average to the run.
  double jitter = 1.0;
  // m, half width of the ribbon centre's offset across the mill (y) from the centre line
  // where the paper lets its ribbons go: 5 mm, small against the trough radius (0.186 m),
  // so a ribbon still lands near the trough's bottom, not on one line.
  double offset_across = 5e-3;
  // m, half width of the offset along the mill axis (x): 10 mm of a mill 0.70 m long; the
  // end walls stay more than 0.3 m away.
  double offset_along = 10e-3;
  // deg, half width of the tilt about release.tilt_deg: the paper's "approximately 60 deg
  // with the horizontal" (section 2.5) is read as 60 +- 5.
  double tilt_band_deg = 5.0;
  // No draws: the paper's single set-up (tests that need one particular impact).
  static ReleaseDrawSpec none() { return {false, 0.0, 0.0, 0.0, 0.0}; }
};

// One ribbon's draws (ReleaseDrawSpec).
struct ReleaseDraw {
  double delay = 0;          // s after the ribbon is due
  double offset_across = 0;  // m, y
  double offset_along = 0;   // m, x
  double tilt_deg = 0;       // deg, release.tilt_deg plus the draw
};

struct BondedReleaseSpec {
  int ribbon_count = 8;        // - (paper 2.4: eight per simulation)
  double tilt_deg = 30.0;      // deg, ribbon length from the vertical (paper 2.4: 30)
  double clearance = 2e-3;     // m, a new ribbon's lowest point above the top of the mill
  double initial_speed = 0.0;  // m/s, downward; 0: at rest, as when the paper's box is removed
  double spacing = 2e-3;       // m: the next ribbon is let go once every sphere of the one
                               // before is this far below the new ribbon's lowest point
  ReleaseDrawSpec draws;       // what the seed draws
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
  std::uint64_t seed = 1;         // the release draws (release.draws) and the bond
                                  // strengths' (bond.strength_cov), each its own stream
  // s, the interval at which a post-processor would see the bar forces (EDEM's analyses read
  // saved time steps): Table 8's columns and events.csv come from instantaneous samples this
  // far apart; 0: every step. The summary reports every step, 1, 5 and 10 ms regardless.
  double sample_interval = 0.0;
  // -, event_histories.csv keeps every n-th sample of each event's record and always its last
  // (so its strain is the event's). 1, every sample, by default: the fines law over a history
  // is first order in the spacing and misses a peak between kept samples, an impact lasts
  // about 100 steps (0.3 ms at A's 3.46 us), and the file is affordable, about 55 bytes per
  // contact step: 76 kB for 2 ribbons and 0.6 s, some 40 MB for a whole case of 8 ribbons
  // (case 1: 272 events of 9.5 ms on average, 750,000 contact steps).
  int history_stride = 1;

  // Stable explicit step for the bonds (scenes/bend/bend.hpp explains the limit: a three-row strip
  // is stable up to factor 0.6 and fails at 0.7). 0.4 keeps a margin of 1.5 for the many
  // contacts of a ribbon in the mill. test_bonded_mill_paper checks that one impact on a bar
  // converges as it is halved twice; docs/validation/bonded_mill.md ("Halving the time step")
  // gives case 1's statistics at half the step beside their scatter between runs that differ
  // by rounding only. The factor multiplies the smallest of sqrt(m / k_n) (A 12.0 us, B
  // 3.55 us), the ribbon sphere's Rayleigh time step (A 19.5 us, B 12.9 us;
  // common/contact_solver.hpp) and the bar-trough pinch limit (A 8.65 us; a B sphere passes
  // the gap untouched): A 3.46 us, B 1.42 us.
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
  double releaseHighest() const;  // over the tilt band (the most upright draw)
  // deg, the rotor's phase at the first release: initial_phase_deg plus the phase draw.
  double drawnInitialPhaseDeg() const;
  // Ribbon k's draws (its delay is 0 for k = 0: the phase draw stands for it).
  ReleaseDraw drawRelease(int k) const;
  // s: every step (0), 1, 5 and 10 ms, and sample_interval if it is none of them.
  std::vector<double> reportedSampleIntervals() const;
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

// The case's name, formula, speed and ribbon length: e.g. "A_50rpm_50mm".
std::string conditionName(const BondedMillSpec& spec);
// A ribbon's pose at release: its width along the mill axis, its length tilted draw.tilt_deg
// from the vertical towards +y, its centre draw.offset_along and draw.offset_across from the
// axis's mid-point, with its lowest point `lowest` m above the axis.
Eigen::Isometry3d releasePose(const RibbonSpec& ribbon, const ReleaseDraw& draw, double lowest);

}  // namespace rm
