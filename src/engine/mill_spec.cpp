// MillSpec's keys and checks: data only, with no world, so that the scene specs and the chain
// link it without Bullet (ribbonmill_engine_data). The mill it describes is built in mill.cpp.
#include <stdexcept>
#include <string>

#include "core/config.hpp"
#include "engine/mill.hpp"

namespace rm {

void MillSpec::registerParams(ParamSet& p, const std::string& prefix, double minBarTroughGap) {
  p.real(prefix + ".bar_radius", &bar_radius, "m", "bar radius (20 mm bars)", 1e-3, 0.1);
  p.real(prefix + ".bar_centre_radius", &bar_centre_radius, "m",
         "radius of the bar centres about the mill axis", 0.02, 2.0);
  p.real(prefix + ".bar_trough_gap", &bar_trough_gap, "m",
         "clearance between bar and trough (0 clumped mill, 1 mm bonded mill; the bonded mill "
         "needs it above 0)",
         minBarTroughGap, 0.05);
  p.real(prefix + ".length_to_diameter", &length_to_diameter, "-",
         "trough length over trough diameter", 0.2, 10.0);
  p.integer(prefix + ".bar_count", &bar_count, "-", "number of bars", 1, 12);
  p.real(prefix + ".speed_rpm", &speed_rpm, "rpm", "rotor speed", 1.0, 300.0);
  p.integer(prefix + ".direction", &direction, "-",
            "+1 counter-clockwise seen from +x (bar rises at +y), -1 clockwise; 0 is refused", -1,
            1);
  p.real(prefix + ".initial_phase_deg", &initial_phase_deg, "deg",
         "angle of bar 0 from +y towards +z at t = 0", -360.0, 360.0);
  // A derived key, so that unset it is written as a comment and a rigid mill's resolved
  // configuration keeps its keys (runs written before the key read the same).
  double key = 0;  // its unit, help and range; derive() rebinds it to the optional
  p.real(prefix + ".trough_stiffness", &key, "N/m",
         "per contact: the sieve mesh's local stiffness behind the trough, in series with each "
         "sphere's Hertz contact (0: rigid; contact.model hertz only; notes/bar-sweeps.md)",
         0.0, 1e12);
  p.derive(
      prefix + ".trough_stiffness", &trough_stiffness, [] { return 0.0; }, "a rigid trough (0)");
}

void MillSpec::validate(const std::string& prefix) const {
  if (direction != 1 && direction != -1) {
    throw std::invalid_argument(prefix + ".direction: " + std::to_string(direction) +
                                " is neither +1 (counter-clockwise) nor -1 (clockwise)");
  }
  if (!(bar_radius < bar_centre_radius)) {
    throw std::invalid_argument(prefix + ".bar_radius, " + prefix + ".bar_centre_radius: bars of " +
                                "radius " + formatReal(bar_radius) + " m on a circle of radius " +
                                formatReal(bar_centre_radius) +
                                " m reach the mill axis (the bar radius must be the smaller)");
  }
}

}  // namespace rm
