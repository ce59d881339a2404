#include "engine/feeder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/config.hpp"
#include "core/random.hpp"
#include "engine/mill.hpp"
#include "engine/ribbon.hpp"

namespace rm {

void FeederSpec::registerParams(ParamSet& p, const std::string& prefix) {
  p.integer(prefix + ".ribbon_count", &ribbon_count, "-", "ribbons fed", 1, 100000);
  p.real(prefix + ".interval", &interval, "s", "time between releases", 0.05, 100.0);
  p.real(prefix + ".initial_speed", &initial_speed, "m/s", "downward speed at release", 0.0, 20.0);
  p.real(prefix + ".clearance", &clearance, "m",
         "height of a new ribbon's lowest point above the top of the mill", 0.0, 1.0);
  p.choice(prefix + ".position", &position,
           {{"centre", ReleasePosition::Centre}, {"spread", ReleasePosition::Spread}},
           "over the mill axis, or uniformly spread across the opening");
  p.choice(prefix + ".orientation", &orientation,
           {{"width_along_axis", ReleaseOrientation::WidthAlongAxis},
            {"width_across_axis", ReleaseOrientation::WidthAcrossAxis},
            {"random_yaw", ReleaseOrientation::RandomYaw}},
           "which way the ribbon's width points (its long side is vertical)");
  p.flag(prefix + ".random_phase", &random_phase,
         "delay each release by a uniform random fraction of one bar-pass interval");
  p.real(prefix + ".first_release", &first_release, "s", "time of the first release", 0.0, 1e4);
}

std::vector<RibbonRelease> planReleases(const FeederSpec& feeder, const MillSpec& mill,
                                        const RibbonSpec& ribbon, std::uint64_t seed) {
  Rng rng(seed);
  const double R = mill.troughRadius();
  const double halfWidth = 0.5 * ribbon.gridWidth();
  const double halfThickness = ribbon.sphere_radius;
  std::vector<RibbonRelease> out;
  out.reserve(feeder.ribbon_count);
  for (int k = 0; k < feeder.ribbon_count; ++k) {
    RibbonRelease r;
    r.index = k;
    // Draw in a fixed order (phase, yaw, position) whatever the options, so that changing one
    // option does not reshuffle the others' draws.
    const double phaseDraw = rng.uniform();
    const double yawDraw = rng.uniform();
    const double positionDraw = rng.uniform();
    r.time = feeder.first_release + k * feeder.interval +
             (feeder.random_phase ? phaseDraw * mill.barPassInterval() : 0.0);
    double yaw = 0.0;  // heading of the width axis from +x (the mill axis), about +z
    switch (feeder.orientation) {
      case ReleaseOrientation::WidthAlongAxis:
        yaw = 0.0;
        break;
      case ReleaseOrientation::WidthAcrossAxis:
        yaw = 0.5 * std::numbers::pi;
        break;
      case ReleaseOrientation::RandomYaw:
        yaw = std::numbers::pi * yawDraw;
        break;
    }
    r.yaw_deg = yaw * 180.0 / std::numbers::pi;
    // Ribbon frame: x width, y thickness, z length (vertical at release).
    r.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // Half extent across the opening (world y) of the rotated ribbon.
    const double halfY =
        std::abs(std::sin(yaw)) * halfWidth + std::abs(std::cos(yaw)) * halfThickness;
    double y = 0.0;
    if (feeder.position == ReleasePosition::Spread) {
      const double room = R - halfY - 1e-4;  // 0.1 mm off the side walls
      if (room <= 0) throw std::invalid_argument("ribbon wider than the mill opening");
      y = -room + 2.0 * room * positionDraw;
    }
    const double bottom = R + feeder.clearance;  // lowest sphere surface
    r.centre = Eigen::Vector3d(0.0, y, bottom + 0.5 * ribbon.gridLength());
    r.velocity = Eigen::Vector3d(0.0, 0.0, -feeder.initial_speed);
    out.push_back(r);
  }
  return out;
}

}  // namespace rm
