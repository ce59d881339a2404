// Hertz's elastic impact in closed form, for the contact-law tests (test_contact_law and
// test_hertz_world).
#pragma once

#include <cmath>

namespace rm::testing {

// Hertz's elastic impact at relative normal speed v (Johnson, Contact Mechanics, 11.1): the
// largest overlap d = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), the peak force 4/3 E* sqrt(R*) d^1.5
// and the duration 2.9432 d / v (the exact integral of the elastic impact).
struct Hertz {
  double overlap, force, duration;
};
inline Hertz hertz(double eStar, double rStar, double mStar, double v) {
  Hertz h;
  h.overlap = std::pow(15.0 * mStar * v * v / (16.0 * eStar * std::sqrt(rStar)), 0.4);
  h.force = 4.0 / 3.0 * eStar * std::sqrt(rStar) * std::pow(h.overlap, 1.5);
  h.duration = 2.9432 * h.overlap / v;
  return h;
}

}  // namespace rm::testing
