#include "bonded_mill/bonded_mill_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "core/config.hpp"

namespace rm {

RibbonSpec BondedMillSpec::formulaRibbon(Formula which) {
  return formulaBondedRibbon(which);
}

TimeStepLimits BondedMillSpec::stepLimits() const {
  const RibbonSpec r = resolvedRibbon();
  const BondSection s = bondSection(resolvedBond(), r.sphere_radius, 2 * r.sphere_radius);
  // The world step is the bond step here (kernel bonds sub-cycle within it).
  TimeStepLimits l =
      timeStepLimits(solver.contact_model, r.sphereMass(), s.k_normal, r.sphere_radius, r.density);
  if (solver.contact_model == ContactModel::Hertz) {
    // A sphere wider than the bar-trough gap is squeezed through it between two Hertz
    // contacts, stiffer together than its bonds (contact_solver.hpp).
    const BondStepLimit grid = gridBondStepLimit(resolvedBond(), r.sphere_radius, r.sphereMass(),
                                                 r.spheresLong(), r.spheresWide());
    l.pinch = pinchTimeScale(l.bond, grid.omega, r.sphere_radius, r.sphereMass(), mill.bar_radius,
                             mill.bar_trough_gap,
                             HertzMindlinLaw::between(Material::Ribbon, Material::Steel, contact));
  }
  return l;
}

double BondedMillSpec::autoTimeStep() const {
  // Hertz contacts: the smallest of the bond's, the Rayleigh and the pinch limit; the pinch
  // governs for A (8.65 us against the bond's 12.0 and Rayleigh's 19.5), the bond's for B
  // (3.55 us against 12.9; a B sphere passes the 1 mm gap untouched).
  return time_step_factor * stepLimits().governing();
}

double BondedMillSpec::plannedEndTime() const {
  // From rest a ribbon clears the next one's release height after falling its own vertical
  // extent plus the spacing: t = sqrt(2 h / g). The estimate only feeds the time-left display.
  const RibbonSpec r = resolvedRibbon();
  const double h = r.length + 2 * r.sphere_radius + release.spacing;
  const double fall = std::sqrt(2 * h / 9.81);
  return release.ribbon_count * fall + duration;
}

ShearEventRules BondedMillSpec::eventRules() const {
  ShearEventRules r;
  r.time_step = timeStep();
  r.merge_gap = merge_gap;
  r.sphere_diameter = resolvedRibbon().sphereDiameter();
  r.bar_speed = mill.barSpeed();
  r.gap = mill.bar_trough_gap;
  r.cell.sheet_thickness = cell_height;
  return r;
}

void BondedMillSpec::registerParams(ParamSet& p) {
  registerFormulaRibbon(p, formula, ribbon, bond, bond_overrides);
  // Eq. 2 divides by the bar-trough gap, so the bonded mill needs one; 10 um is far below any
  // sphere (0.9-1.8 mm) and keeps the strain finite.
  mill.registerParams(p, "mill", 1e-5);
  p.integer("release.ribbon_count", &release.ribbon_count, "-", "ribbons released one at a time", 1,
            1000);
  p.real("release.tilt_deg", &release.tilt_deg, "deg",
         "ribbon length from the vertical at release (in the plane across the mill)", 0.0, 90.0);
  p.real("release.clearance", &release.clearance, "m",
         "lowest point of a new ribbon above the top of the mill", 0.0, 1.0);
  p.real("release.initial_speed", &release.initial_speed, "m/s",
         "downward speed at release (0: at rest)", 0.0, 20.0);
  p.real("release.spacing", &release.spacing, "m",
         "the next ribbon is let go once the one before is this far below its lowest point", 0.0,
         1.0);
  p.flag("casing.enabled", &casing.enabled,
         "close the mill: end walls and side walls carried up to a roof (false: open above the "
         "mill's walls)");
  p.real("casing.roof_height", &casing.roof_height, "m",
         "underside of the casing's roof above the mill axis", 0.0, 10.0);
  p.real("casing.thickness", &casing.thickness, "m", "thickness of the casing's walls and roof",
         1e-3, 1.0);
  p.flag("mill.trough_sieve", &trough_sieve.enabled,
         "the trough is a mesh: fragments below mill.trough_aperture leave when they touch it");
  p.real("mill.trough_aperture", &trough_sieve.aperture, "m", "square hole side of the trough",
         1e-5, 0.1);
  p.real("mill.trough_touch", &trough_sieve.touch, "-",
         "a sphere within this fraction of its radius of the trough touches it", 0.0, 1.0);
  registerBondedSolver(p, contact, solver, &time_step_factor,
                       "the bars through their own capsule contacts, the trough, walls, casing "
                       "and sphere pairs through the world's",
                       "sqrt(sphere mass / bond k_n), with contact.model hertz of the smallest "
                       "of that, the ribbon sphere's Rayleigh time step and the pinch limit of "
                       "a sphere squeezed through the bar-trough gap (A: pinch 8.65 us, bond "
                       "12.0 us, Rayleigh 19.5 us; B: bond 3.55 us, Rayleigh 12.9 us, no "
                       "pinch)");
  p.real("run.duration", &duration, "s", "simulated time after the last release", 0.0, 1000.0);
  p.real("run.merge_gap", &merge_gap, "s",
         "contact runs on a bar separated by at most this gap are one shearing event", 0.0, 1.0);
  p.real("run.cell_height", &cell_height, "m",
         "h of Eq. 4 for the equivalent shear-cell rotation (0.9 mm reproduces the paper's)", 1e-6,
         0.1);
  p.real("run.series_interval", &series_interval, "s", "per-bar time series row interval", 1e-7,
         1.0);
  p.real("run.escape_margin", &escape_margin, "m",
         "a sphere this far outside the casing (without one: the mill) has escaped and the run is "
         "unstable",
         1e-3, 10.0);
  p.seed("run.seed", &seed, "seed of the bond strength draws");
}

void BondedMillSpec::validate() const {
  validateSetup();
  const RibbonSpec r = resolvedRibbon();
  const BondSpec b = resolvedBond();
  // The factor multiplies the governing limit (the bond's for the formulas).
  checkBondStep(
      timeStep(), solver.time_step, time_step_factor, stepLimits().governing(),
      gridBondStepLimit(b, r.sphere_radius, r.sphereMass(), r.spheresLong(), r.spheresWide()));
}

void BondedMillSpec::validateSetup() const {
  const RibbonSpec rb = resolvedRibbon();
  const BondSpec bd = resolvedBond();
  rb.check("ribbon");
  if (!(mill.bar_trough_gap > 0)) {
    throw std::invalid_argument(
        "mill.bar_trough_gap: must be > 0 (Eq. 2 divides by the gap; the paper's is 1 mm)");
  }
  checkBondBackend(solver.contact_model, bd.backend);
  if (trough_sieve.enabled && (bd.backend != BondBackend::Kernel || bd.substeps != 1)) {
    throw std::invalid_argument(
        "mill.trough_sieve: needs bond.backend kernel and bond.substeps 1 (an exited fragment is "
        "taken out of the world while its bonds stay)");
  }
  if (casing.enabled) {
    const double wallTop = 2 * mill.troughRadius() + 0.02;  // the mill's end walls (mill.cpp)
    if (!(casing.roof_height > wallTop)) {
      throw std::invalid_argument("casing.roof_height: must be above the mill's end walls (" +
                                  std::to_string(wallTop) + " m)");
    }
    if (!(casing.roof_height > releaseHighest())) {
      throw std::invalid_argument("casing.roof_height: must be above a ribbon at its release (" +
                                  std::to_string(releaseHighest()) + " m)");
    }
  }
  if (series_interval < timeStep()) {
    throw std::invalid_argument("run.series_interval: must be at least one time step");
  }
}

Eigen::Isometry3d releasePose(const BondedMillSpec& spec, const RibbonSpec& ribbon, double lowest) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(-spec.release.tilt_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX())
          .toRotationMatrix();
  double minZ = 1e9;
  for (const Eigen::Vector3d& c : ribbon.centres()) {
    minZ = std::min(minZ, (pose.linear() * c).z());
  }
  pose.translation() = Eigen::Vector3d(0, 0, lowest + ribbon.sphere_radius - minZ);
  return pose;
}

double BondedMillSpec::releaseHighest() const {
  const RibbonSpec r = resolvedRibbon();
  const Eigen::Isometry3d pose = releasePose(*this, r, releaseLowest());
  double top = -1e9;
  for (const Eigen::Vector3d& c : r.centres()) top = std::max(top, (pose * c).z());
  return top + r.sphere_radius;
}

std::string conditionName(const BondedMillSpec& spec) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%.0frpm_%.0fmm", formulaName(spec.formula),
                spec.mill.speed_rpm, 1e3 * spec.resolvedRibbon().length);
  return name;
}

}  // namespace rm
