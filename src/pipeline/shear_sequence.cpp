#include "pipeline/shear_sequence.hpp"

#include <cmath>
#include <stdexcept>

#include "core/config.hpp"

namespace rm {

ShearSequence sieveBetweenEvents(const std::vector<std::vector<Fragment>>& events, double aperture,
                                 double tolerance) {
  ShearSequence s;
  if (events.empty()) throw std::invalid_argument("no shearing events");
  double passed = 0;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const double in = totalMass(events[k]);
    if (k == 0) {
      if (!(in > 0)) throw std::invalid_argument("event 1 holds no mass");
      s.m_shear = in;
    } else if (std::abs(in - s.retained.back()) > tolerance * s.m_shear) {
      throw std::invalid_argument(
          "event " + std::to_string(k + 1) + " holds " + formatReal(in) + " kg, but " +
          formatReal(s.retained.back()) + " kg stayed on the " + formatReal(1e3 * aperture) +
          " mm sieve after event " + std::to_string(k) + ": masses do not add up");
    }
    const SieveSplit split = splitAt(events[k], aperture);
    passed += totalMass(split.passed);
    s.product.insert(s.product.end(), split.passed.begin(), split.passed.end());
    s.retained.push_back(totalMass(split.retained));
    // passed / m_shear rounds to at most a few ulps above 1 when everything has passed.
    s.cumulative.push_back(std::min(1.0, passed / s.m_shear));
    if (split.retained.empty()) {
      s.cumulative.back() = 1.0;
      if (k + 1 < events.size()) {
        throw std::invalid_argument("event " + std::to_string(k + 2) +
                                    " follows an event after which everything had passed");
      }
    }
  }
  return s;
}

}  // namespace rm
