#include "shear_cell/shear_cell_snapshot.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "common/ribbon_snapshot.hpp"
#include "shear_cell/shear_cell.hpp"

namespace rm {

namespace {
Eigen::Vector3d turned(const Eigen::Vector3d& p) {
  return Eigen::Vector3d(p.x(), -p.z(), p.y());
}
}  // namespace

SceneSnapshot shearCellSnapshot(const ShearCellScene& scene) {
  const ShearCellSpec& spec = scene.spec();
  SceneSnapshot s = fragmentSnapshot(scene.time());
  int groupBase = 0;
  for (int k = 0; k < scene.pieceCount(); ++k) {
    const BondedRibbon& piece = scene.piece(k);
    const DrawnRibbon drawn = drawRibbonSpheres(s, piece, spec.sphereRadius(), groupBase,
                                                [&scene, k](int i) { return scene.retired(k, i); });
    drawRibbonBonds(s, piece, drawn);
    groupBase += drawn.fragments;
  }
  for (SphereSnapshot& sp : s.spheres) {  // drawn in the cell's frame
    sp.centre = turned(sp.centre);
    sp.velocity = turned(sp.velocity);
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
