#include "bend/bend_snapshot.hpp"

#include "bend/bend.hpp"
#include "common/ribbon_snapshot.hpp"

namespace rm {

namespace {
double acrossHalf(const BendTestSpec& spec) {
  return 0.5 * spec.resolvedRibbon().width + 2e-3;
}
}  // namespace

SceneSnapshot bendTestSnapshot(const BendTestScene& scene) {
  const BendTestSpec& spec = scene.spec();
  const BondedRibbon& ribbon = scene.ribbon();
  SceneSnapshot s = fragmentSnapshot(scene.time());
  drawRibbonBonds(s, ribbon, drawRibbonSpheres(s, ribbon, ribbon.spec().sphere_radius));
  const double h = acrossHalf(spec);
  for (int side : {-1, 1}) {  // support cylinders: axes along y at x = +-span/2, z = 0
    BarSnapshot bar;
    bar.a = Eigen::Vector3d(side * 0.5 * spec.support.span, -h, 0.0);
    bar.b = Eigen::Vector3d(side * 0.5 * spec.support.span, h, 0.0);
    bar.radius = spec.support.radius;
    s.bars.push_back(bar);
  }
  BoxSnapshot blade;
  blade.half_extents = Eigen::Vector3d(0.5 * spec.blade.thickness, h, 0.5 * spec.blade.height);
  blade.centre = Eigen::Vector3d(0.0, 0.0, scene.bladeBottom() + 0.5 * spec.blade.height);
  s.boxes.push_back(blade);
  return s;
}

Eigen::AlignedBox3d bendTestViewBounds(const BendTestSpec& spec) {
  const double h = acrossHalf(spec);
  const RibbonSpec ribbon = spec.resolvedRibbon();
  const double halfX = 0.6 * ribbon.length;
  const double top = spec.support.radius + ribbon.thickness() + 4e-3;
  return Eigen::AlignedBox3d(Eigen::Vector3d(-halfX, -h, -top), Eigen::Vector3d(halfX, h, top));
}

}  // namespace rm
