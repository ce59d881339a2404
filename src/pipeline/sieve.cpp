#include "pipeline/sieve.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/config.hpp"

namespace rm {
namespace {

std::string micrometres(double m) {
  return formatReal(std::round(m * 1e7) / 10.0) + "um";
}

}  // namespace

SieveStack::SieveStack(std::vector<double> apertures) : apertures_(std::move(apertures)) {
  if (apertures_.empty()) throw std::invalid_argument("a sieve stack needs at least one mesh");
  for (std::size_t i = 0; i < apertures_.size(); ++i) {
    if (!(apertures_[i] > 0) || !std::isfinite(apertures_[i])) {
      throw std::invalid_argument("sieve aperture " + formatReal(apertures_[i]) +
                                  " m is not a positive size");
    }
    if (i > 0 && !(apertures_[i] < apertures_[i - 1])) {
      throw std::invalid_argument("sieve apertures must be strictly descending");
    }
  }
}

SieveStack SieveStack::paperStack() {
  return SieveStack({3.35e-3, 1000e-6, 850e-6, 600e-6, 425e-6, 250e-6});
}

std::size_t SieveStack::classOf(double sieve_size) const {
  // Retained on the first mesh it cannot pass (size >= aperture); passes when size < aperture.
  for (std::size_t i = 0; i < apertures_.size(); ++i) {
    if (!(sieve_size < apertures_[i])) return i;
  }
  return apertures_.size();
}

double SieveStack::lower(std::size_t cls) const {
  return cls < apertures_.size() ? apertures_[cls] : 0.0;
}

double SieveStack::upper(std::size_t cls) const {
  return cls == 0 ? std::numeric_limits<double>::infinity() : apertures_[cls - 1];
}

double SieveStack::midpoint(std::size_t cls) const {
  if (cls == 0) return std::numeric_limits<double>::quiet_NaN();
  return 0.5 * (lower(cls) + upper(cls));
}

std::string SieveStack::label(std::size_t cls) const {
  if (cls == 0) return ">" + micrometres(apertures_[0]);
  if (cls == apertures_.size()) return "<" + micrometres(apertures_.back());
  return micrometres(lower(cls)) + "-" + micrometres(upper(cls));
}

std::size_t SieveStack::meshIndex(double aperture) const {
  for (std::size_t i = 0; i < apertures_.size(); ++i) {
    // Apertures are read from text in metres; 1e-9 relative absorbs decimal round-off only.
    if (std::abs(apertures_[i] - aperture) <= 1e-9 * apertures_[i]) return i;
  }
  throw std::invalid_argument(formatReal(aperture) + " m is not a mesh of the sieve stack");
}

double SieveAnalysis::total() const {
  double t = 0;
  for (double m : retained) t += m;
  return t;
}

SieveAnalysis sieve(const std::vector<Fragment>& fragments, const SieveStack& stack) {
  SieveAnalysis a;
  a.apertures = stack.apertures();
  a.retained.assign(stack.classes(), 0.0);
  a.count.assign(stack.classes(), 0);
  for (const Fragment& f : fragments) {
    const std::size_t c = stack.classOf(f.sieve_size);
    a.retained[c] += f.mass;
    ++a.count[c];
  }
  return a;
}

std::vector<double> cumulativePassing(const SieveAnalysis& a) {
  const double total = a.total();
  std::vector<double> out(a.apertures.size(), 0.0);
  if (!(total > 0)) return out;
  // Sum from the pan upwards so each value is a sum of whole classes (no subtraction, so no
  // round-off below zero and an exact 1 when everything passes).
  double passing = a.retained.back();
  for (std::size_t i = a.apertures.size(); i-- > 0;) {
    out[i] = passing / total;
    passing += a.retained[i];
  }
  return out;
}

std::vector<double> massFractions(const SieveAnalysis& a) {
  const double total = a.total();
  std::vector<double> out(a.retained.size(), 0.0);
  if (!(total > 0)) return out;
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = a.retained[i] / total;
  return out;
}

double fractionRetainedAbove(const SieveAnalysis& a, double aperture) {
  const std::size_t k = SieveStack(a.apertures).meshIndex(aperture);
  const double total = a.total();
  if (!(total > 0)) return 0;
  double above = 0;
  for (std::size_t i = 0; i <= k; ++i) above += a.retained[i];
  return above / total;
}

double fractionPassing(const SieveAnalysis& a, double aperture) {
  const std::size_t k = SieveStack(a.apertures).meshIndex(aperture);
  return cumulativePassing(a)[k];
}

SieveSplit splitAt(const std::vector<Fragment>& fragments, double aperture) {
  SieveSplit s;
  for (const Fragment& f : fragments)
    (f.sieve_size < aperture ? s.passed : s.retained).push_back(f);
  return s;
}

double totalMass(const std::vector<Fragment>& fragments) {
  double t = 0;
  for (const Fragment& f : fragments) t += f.mass;
  return t;
}

}  // namespace rm
