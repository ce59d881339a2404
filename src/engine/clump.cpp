#include "engine/clump.hpp"

#include <numbers>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/world.hpp"

namespace rm {

MassProperties sphereUnionMassProperties(const std::vector<Eigen::Vector3d>& centres,
                                         const std::vector<double>& radii, double density) {
  if (centres.size() != radii.size() || centres.empty()) {
    throw std::invalid_argument("sphereUnionMassProperties: need one radius per centre");
  }
  MassProperties p;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double r = radii[k];
    const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    p.mass += m;
    p.centre += m * centres[k];
  }
  p.centre /= p.mass;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double r = radii[k];
    const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const Eigen::Vector3d d = centres[k] - p.centre;
    p.inertia += (0.4 * m * r * r) * Eigen::Matrix3d::Identity();
    p.inertia += m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p.inertia);
  p.principal_moments = eig.eigenvalues();
  p.principal_axes = eig.eigenvectors();
  if (p.principal_axes.determinant() < 0) p.principal_axes.col(2) *= -1.0;
  // A symmetric grid's tensor is diagonal in the grid frame; snap round-off so that the body
  // frame is exactly a permutation of the ribbon frame.
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      if (std::abs(p.principal_axes(r, c)) < 1e-12) p.principal_axes(r, c) = 0.0;
    }
  }
  return p;
}

ClumpTemplate::ClumpTemplate(const RibbonSpec& spec) : spec_(spec) {
  if (!(spec.sphere_radius > 0) || spec.spheresWide() < 1 || spec.spheresLong() < 1) {
    throw std::invalid_argument("ClumpTemplate: empty sphere grid");
  }
  const auto centres = spec.centres();
  const double r = spec.sphere_radius;
  props_ = sphereUnionMassProperties(centres, std::vector<double>(centres.size(), r), spec.density);
  sphere_ = std::make_unique<btSphereShape>(r);
  // Children are placed in the principal frame, so the body frame is the principal frame.
  compound_ = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true,
                                                static_cast<int>(centres.size()));
  const Eigen::Matrix3d bodyFromRibbon = props_.principal_axes.transpose();
  bodyCentres_.reserve(centres.size());
  for (const auto& c : centres) {
    const Eigen::Vector3d b = bodyFromRibbon * (c - props_.centre);
    bodyCentres_.push_back(b);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(b.x(), b.y(), b.z()));
    compound_->addChildShape(t, sphere_.get());
  }
}

ClumpTemplate::~ClumpTemplate() = default;

Shape* ClumpTemplate::shape() const {
  return shapeHandle(compound_.get());
}

}  // namespace rm
