#include "pipeline/residence_time.hpp"

#include <stdexcept>

#include "core/config.hpp"

namespace rm {

double shearInterval(double speed_rpm, int bars) {
  if (!(speed_rpm > 0)) throw std::invalid_argument("mill speed must be > 0 rpm");
  if (bars < 1) throw std::invalid_argument("the mill needs at least one bar");
  return 60.0 / (speed_rpm * bars);
}

std::vector<double> perEventPassing(const std::vector<double>& cumulative) {
  std::vector<double> x(cumulative.size());
  double previous = 0;
  for (std::size_t k = 0; k < cumulative.size(); ++k) {
    const double c = cumulative[k];
    if (!(c >= 0 && c <= 1)) {
      throw std::invalid_argument("cumulative passing " + formatReal(c) + " after event " +
                                  std::to_string(k + 1) + " is outside [0, 1]");
    }
    if (c < previous) {
      throw std::invalid_argument("cumulative passing decreases at event " + std::to_string(k + 1) +
                                  " (" + formatReal(previous) + " -> " + formatReal(c) + ")");
    }
    x[k] = c - previous;
    previous = c;
  }
  return x;
}

ResidenceTimeCurve residenceTime(const ResidenceTimeInput& in) {
  if (!(in.t_shear >= 0)) throw std::invalid_argument("t_shear must be >= 0 s");
  if (!(in.shearable_fraction > 0 && in.shearable_fraction <= 1)) {
    throw std::invalid_argument("m_shear / m_impact must be in (0, 1]");
  }
  ResidenceTimeCurve curve;
  curve.condition = in.condition;
  curve.t_interval = shearInterval(in.speed_rpm, in.bars);
  curve.t_cycle = in.t_shear + curve.t_interval;
  curve.shearable_fraction = in.shearable_fraction;
  const std::vector<double> x = perEventPassing(in.cumulative_passing);
  double sum = 0;  // sum_{1..N} x_shear, Eq. 5
  for (std::size_t k = 0; k < x.size(); ++k) {
    const int n = static_cast<int>(k) + 1;
    sum += x[k];
    ResidencePoint p;
    p.events = n;
    p.t_res = n * curve.t_cycle;
    p.x_shear = x[k];
    p.fraction_exited = in.shearable_fraction * sum;
    curve.points.push_back(p);
    if (curve.events_to_all_passed == 0 && in.cumulative_passing[k] == 1.0) {
      curve.events_to_all_passed = n;
    }
  }
  return curve;
}

}  // namespace rm
