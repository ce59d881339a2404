#include "engine/bonded_ribbon.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "core/config.hpp"
#include "engine/physics_world.hpp"

namespace rm {

int BondedRibbonSpec::spheresLong() const {
  return static_cast<int>(std::lround(length / (2 * sphere_radius)));
}
int BondedRibbonSpec::spheresWide() const {
  return static_cast<int>(std::lround(width / (2 * sphere_radius)));
}
double BondedRibbonSpec::sphereMass() const {
  return density * 4.0 / 3.0 * std::numbers::pi * std::pow(sphere_radius, 3);
}

void BondedRibbonSpec::registerParams(ParamSet& p, const std::string& prefix) {
  p.real(prefix + ".sphere_radius", &sphere_radius, "m", "radius of the ribbon's spheres", 1e-5,
         0.05);
  p.real(prefix + ".length", &length, "m",
         "ribbon length; spheres along it = round(length / sphere diameter)", 1e-4, 1.0);
  p.real(prefix + ".width", &width, "m",
         "ribbon width; spheres across it = round(width / sphere diameter)", 1e-4, 1.0);
  p.real(prefix + ".density", &density, "kg/m^3", "ribbon density", 100.0, 30000.0);
}

std::vector<Eigen::Vector3d> BondedRibbon::gridCentres(const BondedRibbonSpec& spec) {
  const int nl = spec.spheresLong(), nw = spec.spheresWide();
  const double d = 2 * spec.sphere_radius;
  std::vector<Eigen::Vector3d> c;
  c.reserve(static_cast<std::size_t>(nl) * nw);
  for (int i = 0; i < nl; ++i) {
    for (int j = 0; j < nw; ++j) {
      c.emplace_back((i - 0.5 * (nl - 1)) * d, (j - 0.5 * (nw - 1)) * d, 0.0);
    }
  }
  return c;
}

BondedRibbon::BondedRibbon(PhysicsWorld& world, const BondedRibbonSpec& spec, const BondSpec& bond,
                           const Eigen::Vector3d& centre, std::uint64_t seed)
    : world_(world), spec_(spec) {
  const int nl = spec.spheresLong(), nw = spec.spheresWide();
  if (nl < 1 || nw < 1) throw std::invalid_argument("ribbon smaller than one sphere");
  // A sphere's own shape is exact in Bullet (its margin is its radius).
  shape_ = std::make_unique<btSphereShape>(spec.sphere_radius);
  const double m = spec.sphereMass();
  const double I = 0.4 * m * spec.sphere_radius * spec.sphere_radius;
  BodyInfo info;
  info.material = Material::Ribbon;
  info.tag = kBondedSphereTag;
  info.rolling_radius = spec.sphere_radius;
  int i = 0;
  for (const Eigen::Vector3d& c : gridCentres(spec)) {
    const Eigen::Vector3d p = centre + c;
    info.index = i++;
    spheres_.push_back(world.addDynamic(
        shape_.get(), m, btVector3(I, I, I),
        btTransform(btQuaternion::getIdentity(), btVector3(p.x(), p.y(), p.z())), info));
  }
  bonds_ = std::make_unique<BondNetwork>(world, bond, seed);
  // Along the length first, then across, in grid order: creation order fixes the strength
  // draws, so the same seed gives the same ribbon.
  const double r = spec.sphere_radius;
  for (int a = 0; a < nl; ++a) {
    for (int b = 0; b < nw; ++b) {
      if (a + 1 < nl)
        bonds_->add(spheres_[id(a, b)], id(a, b), r, spheres_[id(a + 1, b)], id(a + 1, b), r);
      if (b + 1 < nw)
        bonds_->add(spheres_[id(a, b)], id(a, b), r, spheres_[id(a, b + 1)], id(a, b + 1), r);
    }
  }
}

BondedRibbon::~BondedRibbon() {
  bonds_.reset();
  for (btRigidBody* s : spheres_) world_.removeBody(s);
}

Eigen::Vector3d BondedRibbon::position(int i) const {
  const btVector3 p = spheres_[i]->getCenterOfMassPosition();
  return {p.x(), p.y(), p.z()};
}

int BondedRibbon::fragmentCount() const {
  int n = 0;
  fragmentLabels(*bonds_, sphereCount(), &n);
  return n;
}

}  // namespace rm
