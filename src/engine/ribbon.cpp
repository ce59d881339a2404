#include "engine/ribbon.hpp"

#include <cmath>
#include <numbers>

#include "core/config.hpp"

namespace rm {

int RibbonSpec::spheresLong() const {
  return static_cast<int>(std::lround(length / (2 * sphere_radius)));
}
int RibbonSpec::spheresWide() const {
  return static_cast<int>(std::lround(width / (2 * sphere_radius)));
}
double RibbonSpec::sphereMass() const {
  return density * 4.0 / 3.0 * std::numbers::pi * std::pow(sphere_radius, 3);
}

std::vector<Eigen::Vector3d> RibbonSpec::centres() const {
  const int nl = spheresLong(), nw = spheresWide();
  const double d = sphereDiameter();
  std::vector<Eigen::Vector3d> c;
  c.reserve(static_cast<std::size_t>(nl) * nw);
  for (int i = 0; i < nl; ++i) {
    for (int j = 0; j < nw; ++j) {
      c.emplace_back((j - 0.5 * (nw - 1)) * d, 0.0, (i - 0.5 * (nl - 1)) * d);
    }
  }
  return c;
}

void RibbonSpec::registerParams(ParamSet& p, const std::string& prefix) {
  p.real(prefix + ".sphere_radius", &sphere_radius, "m", "radius of the ribbon's spheres", 1e-5,
         0.05);
  p.real(prefix + ".length", &length, "m",
         "ribbon length; spheres along it = round(length / sphere diameter)", 1e-4, 1.0);
  p.real(prefix + ".width", &width, "m",
         "ribbon width; spheres across it = round(width / sphere diameter)", 1e-4, 1.0);
  p.real(prefix + ".density", &density, "kg/m^3", "ribbon density", 100.0, 30000.0);
}

}  // namespace rm
