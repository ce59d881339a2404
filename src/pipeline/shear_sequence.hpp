// Shearing events with sieving in between (paper 2.6): after each event the cell's contents are
// sieved at 3.35 mm (the mill outlet); what passes is product, what stays is sheared again.
// Given the cell's contents after each event (from a simulated shear cell, or fragments
// measured in the lab), this yields the Table 9 passing series and the product fragments.
#pragma once

#include <vector>

#include "pipeline/sieve.hpp"

namespace rm {

inline constexpr double kOutletSieve = 3.35e-3;  // m, the paper's sieve for the 3 mm outlet

struct ShearSequence {
  double m_shear = 0;              // kg, the mass of the first event (all sheared mass)
  std::vector<double> cumulative;  // fraction of m_shear passed after events 1..N
  std::vector<double> retained;    // kg left on the sieve after each event
  std::vector<Fragment> product;   // everything that passed, in event order
};

// `events[k]` holds the cell's contents after event k+1. Mass is conserved in the cell, so
// event k+1 must hold what stayed on the sieve after event k: a relative difference above
// `tolerance` throws std::invalid_argument naming the event.
ShearSequence sieveBetweenEvents(const std::vector<std::vector<Fragment>>& events,
                                 double aperture = kOutletSieve, double tolerance = 1e-6);

}  // namespace rm
