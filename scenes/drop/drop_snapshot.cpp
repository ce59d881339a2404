#include "drop/drop_snapshot.hpp"

#include <algorithm>
#include <vector>

#include "drop/drop.hpp"
#include "engine/body_state.hpp"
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
  SceneSnapshot s;
  s.time = scene.time();
  s.group_name = "fragment";
  const double h = drawnHalf(spec);
  BoxSnapshot base;  // a 1 mm slice of the floor: the renderer draws it, not its thickness
  base.half_extents =
      Eigen::Vector3d(h, std::max(h, 0.5 * spec.resolvedRibbon().width + 5e-3), 0.5e-3);
  base.centre = Eigen::Vector3d(0, 0, -0.5e-3);
  s.boxes.push_back(base);
  const BondedRibbon* ribbon = scene.ribbon();
  if (!ribbon) return s;
  int fragments = 0;
  const std::vector<int> label = fragmentLabels(ribbon->bonds(), ribbon->sphereCount(), &fragments);
  for (int i = 0; i < ribbon->sphereCount(); ++i) {
    SphereSnapshot sp;
    sp.centre = ribbon->position(i);
    sp.radius = spec.resolvedRibbon().sphere_radius;
    sp.group = label[i];
    sp.velocity = bodyState(ribbon->sphere(i)).velocity;
    s.spheres.push_back(sp);
  }
  // A broken bond is marked for 1 ms after it breaks, and only while its two spheres are
  // still within two diameters: later, or farther, the marks would hide the fragments (a
  // shattered B ribbon has over a thousand).
  const BondNetwork& bonds = ribbon->bonds();
  std::vector<char> recent(bonds.size(), 0);
  for (const BrokenBond& b : bonds.broken()) {
    if (b.time > scene.ribbonTime() - 1e-3) recent[b.bond] = 1;
  }
  const double near = 2 * spec.resolvedRibbon().sphereDiameter();
  for (int b = 0; b < bonds.size(); ++b) {
    if (!bonds.alive(b) &&
        (!recent[b] ||
         (s.spheres[bonds.sphereA(b)].centre - s.spheres[bonds.sphereB(b)].centre).norm() > near)) {
      continue;
    }
    BondSnapshot bs;
    bs.a = bonds.sphereA(b);
    bs.b = bonds.sphereB(b);
    bs.broken = !bonds.alive(b);
    s.bonds.push_back(bs);
  }
  return s;
}

Eigen::AlignedBox3d dropTestViewBounds(const DropTestSpec& spec) {
  const double h = drawnHalf(spec);
  const double w = std::max(h, 0.5 * spec.resolvedRibbon().width + 5e-3);
  const double top = spec.resolvedRibbon().length + 2e-3;  // the ribbon standing at up to 90 deg
  return Eigen::AlignedBox3d(Eigen::Vector3d(-h, -w, -2e-3), Eigen::Vector3d(h, w, top));
}

}  // namespace rm
