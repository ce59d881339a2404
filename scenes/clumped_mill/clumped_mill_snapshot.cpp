#include "clumped_mill/clumped_mill_snapshot.hpp"

#include <tuple>

#include "engine/body_state.hpp"

namespace rm {

MillGeometry millGeometry(const MillSpec& spec) {
  MillGeometry m;
  m.trough_radius = spec.troughRadius();
  m.length = spec.length();
  m.wall_top = spec.troughRadius();
  m.chute_top = 2.0 * spec.troughRadius();  // mill.cpp: side walls from z = 0 to z = 2R
  return m;
}

BarSnapshot barSnapshot(const MillSpec& spec, int i, double t) {
  BarSnapshot b;
  std::tie(b.a, b.b) = spec.barAxis(i, t);
  b.radius = spec.bar_radius;
  return b;
}

Eigen::AlignedBox3d clumpedMillViewBounds(const ClumpedMillSpec& spec) {
  const double R = spec.mill.troughRadius();
  const double h = 0.5 * spec.mill.length();
  // Ribbons are created with their lowest point `clearance` above the mill top, long side
  // vertical; show them whole, plus a little air.
  const double top = R + spec.feeder.clearance + spec.resolvedRibbon().gridLength() + 0.01;
  return Eigen::AlignedBox3d(Eigen::Vector3d(-h, -R, -R), Eigen::Vector3d(h, R, top));
}

SceneSnapshot clumpedMillSnapshot(const ClumpedMillScene& scene, double t) {
  const ClumpedMillSpec& spec = scene.spec();
  const double dt = spec.solver.time_step;
  SceneSnapshot s;
  // Within half a step of now: the current state, labelled with the scene's clock.
  const bool now = t > scene.time() - 0.5 * dt;
  s.time = now ? scene.time() : t;
  s.group_name = "ribbon";
  s.has_mill = true;
  s.mill = millGeometry(spec.mill);
  for (int i = 0; i < spec.mill.bar_count; ++i) s.bars.push_back(barSnapshot(spec.mill, i, s.time));

  const auto& local = scene.clump().bodyFrameCentres();
  const double radius = scene.clump().spec().sphere_radius;
  for (const auto& l : scene.live()) {
    if (!now && scene.releases()[l.id].time > t) continue;  // not yet released at t
    const BodyState body = bodyState(l.body);
    for (const auto& c : local) {
      SphereSnapshot sp;
      sp.centre = body.pointAt(c);
      sp.radius = radius;
      sp.group = l.id;
      sp.velocity = body.velocityAt(c);
      s.spheres.push_back(sp);
    }
  }
  return s;
}

}  // namespace rm
