#include "shear_cell/shear_cell_snapshot.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/body_state.hpp"
#include "engine/bond.hpp"
#include "shear_cell/shear_cell.hpp"

namespace rm {

namespace {
Eigen::Vector3d turned(const Eigen::Vector3d& p) {
  return Eigen::Vector3d(p.x(), -p.z(), p.y());
}
}  // namespace

SceneSnapshot shearCellSnapshot(const ShearCellScene& scene) {
  const ShearCellSpec& spec = scene.spec();
  SceneSnapshot s;
  s.time = scene.time();
  s.group_name = "fragment";
  int groupBase = 0;
  for (int k = 0; k < scene.pieceCount(); ++k) {
    const BondedRibbon& piece = scene.piece(k);
    int count = 0;
    const std::vector<int> label = fragmentLabels(piece.bonds(), piece.sphereCount(), &count);
    std::vector<int> index(piece.sphereCount(), -1);
    for (int i = 0; i < piece.sphereCount(); ++i) {
      if (scene.retired(k, i)) continue;
      SphereSnapshot sp;
      const BodyState b = bodyState(piece.sphere(i));
      sp.centre = turned(b.pose.translation());
      sp.radius = spec.sphereRadius();
      sp.group = groupBase + label[i];
      sp.velocity = turned(b.velocity);
      index[i] = static_cast<int>(s.spheres.size());
      s.spheres.push_back(sp);
    }
    const BondNetwork& bonds = piece.bonds();
    for (int b = 0; b < bonds.size(); ++b) {
      const int ia = index[bonds.sphereA(b)], ib = index[bonds.sphereB(b)];
      if (ia < 0 || ib < 0) continue;
      BondSnapshot bs;
      bs.a = ia;
      bs.b = ib;
      bs.broken = !bonds.alive(b);
      s.bonds.push_back(bs);
    }
    groupBase += count;
  }
  // The base's ridges, turned with the base.
  const AnnularCellGeometry& g = spec.cell;
  const int n = g.ridgeCount();
  const double a0 = scene.baseAngle();
  const double z = 0.5 * g.ridges.height;
  for (int k = 0; k < n; ++k) {
    const double a = a0 + 2 * std::numbers::pi * k / n;
    const Eigen::Vector3d e(std::cos(a), std::sin(a), 0);
    BarSnapshot bar;
    bar.a = turned(g.inner_radius * e + Eigen::Vector3d(0, 0, z));
    bar.b = turned(g.outer_radius * e + Eigen::Vector3d(0, 0, z));
    bar.radius = 0.5 * g.ridges.width;
    s.bars.push_back(bar);
  }
  return s;
}

Eigen::AlignedBox3d shearCellViewBounds(const ShearCellSpec& spec) {
  const double h = spec.cell.outer_radius + 3e-3;
  return Eigen::AlignedBox3d(Eigen::Vector3d(-h, -spec.cell.wall_height, -h),
                             Eigen::Vector3d(h, 0.0, h));
}

}  // namespace rm
