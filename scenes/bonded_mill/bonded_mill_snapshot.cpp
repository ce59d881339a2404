#include "bonded_mill/bonded_mill_snapshot.hpp"

#include <cmath>

#include "clumped_mill/clumped_mill_snapshot.hpp"
#include "engine/body_state.hpp"

namespace rm {

Eigen::AlignedBox3d bondedMillViewBounds(const BondedMillSpec& spec) {
  const double R = spec.mill.troughRadius();
  const double h = 0.5 * spec.mill.length();
  const double top = R + spec.release.clearance + spec.resolvedRibbon().length + 0.01;
  return Eigen::AlignedBox3d(Eigen::Vector3d(-h, -R, -R), Eigen::Vector3d(h, R, top));
}

SceneSnapshot bondedMillSnapshot(const BondedMillScene& scene) {
  const BondedMillSpec& spec = scene.spec();
  SceneSnapshot s;
  s.time = scene.time();
  s.group_name = "fragment";
  s.has_mill = true;
  s.mill = millGeometry(spec.mill);
  for (int i = 0; i < spec.mill.bar_count; ++i) s.bars.push_back(barSnapshot(spec.mill, i, s.time));
  int offset = 0;
  for (int k = 0; k < scene.releasedCount(); ++k) {
    const BondedRibbon& ribbon = scene.ribbon(k);
    int count = 0;
    const std::vector<int> label = fragmentLabels(ribbon.bonds(), ribbon.sphereCount(), &count);
    for (int i = 0; i < ribbon.sphereCount(); ++i) {
      if (scene.exited(k, i)) continue;
      SphereSnapshot sp;
      const BodyState b = bodyState(ribbon.sphere(i));
      sp.centre = b.pose.translation();
      sp.radius = scene.ribbonSpec().sphere_radius;
      sp.group = offset + label[i];
      sp.velocity = b.velocity;
      s.spheres.push_back(sp);
    }
    offset += count;
  }
  return s;
}

}  // namespace rm
