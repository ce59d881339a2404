#include "drop/drop_snapshot.hpp"

#include <algorithm>
#include <vector>

#include "common/ribbon_snapshot.hpp"
#include "drop/drop.hpp"
#include "engine/bond.hpp"

namespace rm {

namespace {
// Half the base slice drawn: the ribbon's length with room for it to slide and spread.
double drawnHalf(const DropTestSpec& spec) {
  return 0.8 * spec.resolvedRibbon().length + 5e-3;
}
}  // namespace

SceneSnapshot dropTestSnapshot(const DropTestScene& scene) {
  const DropTestSpec& spec = scene.spec();
  SceneSnapshot s = fragmentSnapshot(scene.time());
  const double h = drawnHalf(spec);
  BoxSnapshot base;  // a 1 mm slice of the floor: the renderer draws it, not its thickness
  base.half_extents =
      Eigen::Vector3d(h, std::max(h, 0.5 * spec.resolvedRibbon().width + 5e-3), 0.5e-3);
  base.centre = Eigen::Vector3d(0, 0, -0.5e-3);
  s.boxes.push_back(base);
  const BondedRibbon* ribbon = scene.ribbon();
  if (!ribbon) return s;
  const DrawnRibbon drawn = drawRibbonSpheres(s, *ribbon, spec.resolvedRibbon().sphere_radius);
  // A broken bond is marked for 1 ms after it breaks, and only while its two spheres are
  // still within two diameters: later, or farther, the marks would hide the fragments (a
  // shattered B ribbon has over a thousand).
  const BondNetwork& bonds = ribbon->bonds();
  std::vector<char> recent(bonds.size(), 0);
  for (const BrokenBond& b : bonds.broken()) {
    if (b.time > scene.ribbonTime() - 1e-3) recent[b.bond] = 1;
  }
  const double near = 2 * spec.resolvedRibbon().sphereDiameter();
  drawRibbonBonds(s, *ribbon, drawn, [&](int b) {
    const Eigen::Vector3d& a = s.spheres[drawn.index[bonds.sphereA(b)]].centre;
    const Eigen::Vector3d& c = s.spheres[drawn.index[bonds.sphereB(b)]].centre;
    return !bonds.alive(b) && (!recent[b] || (a - c).norm() > near);
  });
  return s;
}

Eigen::AlignedBox3d dropTestViewBounds(const DropTestSpec& spec) {
  const double h = drawnHalf(spec);
  const double w = std::max(h, 0.5 * spec.resolvedRibbon().width + 5e-3);
  const double top = spec.resolvedRibbon().length + 2e-3;  // the ribbon standing at up to 90 deg
  return Eigen::AlignedBox3d(Eigen::Vector3d(-h, -w, -2e-3), Eigen::Vector3d(h, w, top));
}

}  // namespace rm
