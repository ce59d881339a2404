#include "bonded_mill/bonded_mill_snapshot.hpp"

#include <cmath>

#include "clumped_mill/clumped_mill_snapshot.hpp"
#include "common/ribbon_snapshot.hpp"

namespace rm {

Eigen::AlignedBox3d bondedMillViewBounds(const BondedMillSpec& spec) {
  const double R = spec.mill.troughRadius();
  const double h = 0.5 * spec.mill.length();
  const double top = R + spec.release.clearance + spec.resolvedRibbon().length + 0.01;
  return Eigen::AlignedBox3d(Eigen::Vector3d(-h, -R, -R), Eigen::Vector3d(h, R, top));
}

SceneSnapshot bondedMillSnapshot(const BondedMillScene& scene) {
  const BondedMillSpec& spec = scene.spec();
  SceneSnapshot s = fragmentSnapshot(scene.time());
  s.has_mill = true;
  s.mill = millGeometry(spec.mill);
  for (int i = 0; i < spec.mill.bar_count; ++i) s.bars.push_back(barSnapshot(spec.mill, i, s.time));
  int offset = 0;
  for (int k = 0; k < scene.releasedCount(); ++k) {
    const DrawnRibbon drawn =
        drawRibbonSpheres(s, scene.ribbon(k), scene.ribbonSpec().sphere_radius, offset,
                          [&scene, k](int i) { return scene.exited(k, i); });
    offset += drawn.fragments;
  }
  return s;
}

}  // namespace rm
