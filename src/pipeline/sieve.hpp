// Sieving as a model: fragments of known sieve size through a stack of square-mesh sieves.
//
// A fragment's sieve size is the smallest square aperture it can pass. For lab data that is
// usually its second-largest dimension (a flat fragment passes on edge); for a DEM fragment,
// pipeline/fragment_shape.hpp computes it exactly, diagonal passage included. A fragment passes a
// mesh when its sieve size is strictly below the aperture, and is retained on the first (largest)
// mesh it cannot pass; what passes every mesh lands in the pan. Every fragment lands in exactly one
// class, so the retained masses partition the feed: mass balances at every stage by construction
// (summation order is fixed, so the same input gives the same bits).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rm {

struct Fragment {
  double mass = 0;        // kg
  double sieve_size = 0;  // m, smallest square aperture it passes
  double longest = 0;     // m, longest dimension (0 if unknown)
  // True for mass an attrition law wore off (fines_model.hpp), false for a DEM or measured
  // fragment: the PSD reports the two apart, class by class.
  bool from_model = false;
};

// Apertures in strictly descending order, then the pan. Class i < meshes() is "retained on
// mesh i" (sizes in [aperture i, aperture i-1)); class meshes() is the pan (below the finest).
class SieveStack {
 public:
  explicit SieveStack(std::vector<double> apertures);  // m; throws std::invalid_argument
  // The paper's stack (2.6): the 3.35 mm outlet sieve, then 1000, 850, 600, 425, 250 um.
  static SieveStack paperStack();

  const std::vector<double>& apertures() const { return apertures_; }
  std::size_t meshes() const { return apertures_.size(); }
  std::size_t classes() const { return apertures_.size() + 1; }
  std::size_t classOf(double sieve_size) const;
  double lower(std::size_t cls) const;     // m (0 for the pan)
  double upper(std::size_t cls) const;     // m (+inf for the top class)
  double midpoint(std::size_t cls) const;  // m, arithmetic, as the paper's Figs 16-18 (NaN on top)
  std::string label(std::size_t cls) const;  // e.g. "1000-3350um", ">3350um", "<250um"
  // Index of the mesh with this aperture (relative tolerance 1e-9); throws if none.
  std::size_t meshIndex(double aperture) const;

 private:
  std::vector<double> apertures_;
};

struct SieveAnalysis {
  std::vector<double> apertures;   // m, descending
  std::vector<double> retained;    // kg per class: one per mesh, then the pan
  std::vector<std::size_t> count;  // fragments per class (0 for measured sieve data)

  double total() const;  // kg, sum of retained in class order
};

// Sieves `fragments` through `stack`.
SieveAnalysis sieve(const std::vector<Fragment>& fragments, const SieveStack& stack);

// Mass fraction passing each mesh (same order as the apertures): everything retained on finer
// meshes plus the pan, over the total. Non-increasing in mesh size order, in [0, 1].
std::vector<double> cumulativePassing(const SieveAnalysis& a);
// Mass fraction in each class.
std::vector<double> massFractions(const SieveAnalysis& a);
// Fraction of the mass retained on meshes with aperture >= `aperture` (which must be a mesh of
// the analysis): "above 1 mm" is fractionRetainedAbove(a, 1e-3).
double fractionRetainedAbove(const SieveAnalysis& a, double aperture);
// Fraction passing the mesh `aperture`: "below 250 um" is fractionPassing(a, 250e-6).
double fractionPassing(const SieveAnalysis& a, double aperture);

// One sieve: what passes `aperture` and what stays on it (the paper's 3.35 mm sieve between
// shearing events). Order within each part follows the input.
struct SieveSplit {
  std::vector<Fragment> passed;
  std::vector<Fragment> retained;
};
SieveSplit splitAt(const std::vector<Fragment>& fragments, double aperture);

double totalMass(const std::vector<Fragment>& fragments);  // kg, input order

}  // namespace rm
