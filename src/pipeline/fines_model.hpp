// Sub-sphere fines: an attrition law in normal stress and shear strain. NOT CALIBRATED.
//
// Why: a DEM sphere is 1.8 mm (formula A) or 0.9 mm (B), while the primary particles are 40 um
// and 3 um, so fragment counting cannot make anything finer than one sphere; the paper's
// product has a large fraction below 250 um (Figs 16-18). The pipeline needs an explicit model of
// those fines. This is the interface and data format for one, in the power-law form of the
// attrition relations of Neil & Bridgwater (1994) and Hare et al. (2011):
//
//   W = min(1, K (sigma / sigma_ref)^a  Gamma^b)   per shearing event
//
// W is the mass fraction of a fragment worn off as fines in one event at normal stress sigma
// and shear strain Gamma. Check the exact form and normalisation against Neil & Bridgwater
// before calibrating. K, a and b must come from shear-cell tests at several stresses and
// strains (the paper names this as its next step); the project has no such data, so there are
// no default values: the law is only used when a file gives them, and the outputs say whether
// that file claims a calibration (with its source) or not.
#pragma once

#include <string>
#include <vector>

#include "pipeline/sieve.hpp"

namespace rm {

struct AttritionLaw {
  double K = 0;                // -, attrition coefficient
  double stress_exponent = 1;  // a, -
  double strain_exponent = 1;  // b, -
  double stress_ref = 1000;    // Pa, makes K dimensionless
  double fines_size = 0;       // m, sieve size given to the worn-off mass (e.g. 100e-6)
  bool calibrated = false;
  std::string calibration_source;  // required when calibrated
  std::string source;              // the file
};

// fines_model.yaml:
//   model: power_law_attrition
//   K: 1.0e-3
//   stress_exponent: 1.0
//   strain_exponent: 0.5
//   stress_ref_Pa: 1000
//   fines_size_m: 100.0e-6
//   calibrated: false            # true needs calibration_source: "..."
// Throws DataError naming the file, the key and the allowed range.
AttritionLaw readAttritionLaw(const std::string& path);

// W for one event; 0 <= W <= 1.
double attritedFraction(const AttritionLaw& law, double stress, double strain);

// One event: every fragment coarser than the fines size gives W of its mass to one fines
// fragment per parent (sieve size law.fines_size). Mass is conserved: the parent keeps
// mass - W mass and the fines get W mass, so the two add up to the parent's mass to round-off.
std::vector<Fragment> applyAttrition(const std::vector<Fragment>& fragments, double W,
                                     double fines_size);

}  // namespace rm
