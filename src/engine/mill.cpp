#include "engine/mill.hpp"

#include <cmath>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "core/config.hpp"
#include "engine/bullet/trough_shape.hpp"
#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {

Mill::Mill(const MillSpec& spec, PhysicsWorld& world, double startTime)
    : spec_(spec), world_(world) {
  spec.validate("mill");
  const double R = spec.troughRadius();
  const double L = spec.length();
  const double wall = 0.02;  // m, wall thickness: thick walls, so nothing passes through

  // Trough: the lower half cylinder, exact (trough_shape.hpp), on its mesh's backing.
  const double backing = spec.troughStiffness();
  if (backing != 0 && world.contactModel() != ContactModel::Hertz) {
    throw std::invalid_argument("mill.trough_stiffness: " + formatReal(backing) +
                                " N/m needs contact.model hertz (rigid contacts have no backing; "
                                "0 is a rigid trough)");
  }
  auto trough = std::make_unique<TroughShape>(R, L);
  btTransform identity;
  identity.setIdentity();
  BodyInfo troughInfo{nullptr, Material::Steel, mill_tag::trough};
  troughInfo.backing_stiffness = backing;
  addStatic(world, trough.get(), identity, troughInfo);
  shapes_.push_back(std::move(trough));

  // Side walls: y = +-R, from the axis plane up to z = R, plus a chute of the same walls above
  // the mill so that ribbons thrown up by a bar stay in the domain (the real mill has its
  // inlet there). Boxes, not planes: an infinite plane's AABB overlaps every body, so every
  // sphere of every ribbon would be tested against it every step.
  const double sideHeight = 2.0 * R;  // m, from z = 0 to z = 2R
  auto side = std::make_unique<btBoxShape>(btVector3(0.5 * L + wall, 0.5 * wall, 0.5 * sideHeight));
  side->setMargin(1e-4);  // margin lies inside the box; keep it mm-scale
  for (int s : {-1, 1}) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(0, s * (R + 0.5 * wall), 0.5 * sideHeight));
    addStatic(world, side.get(), t, BodyInfo{nullptr, Material::Steel, mill_tag::side_wall, s > 0});
  }
  shapes_.push_back(std::move(side));

  // End walls (the discs holding the bars are flush with them): x = +-L/2.
  auto end = std::make_unique<btBoxShape>(btVector3(0.5 * wall, R + wall, 1.5 * R + wall));
  end->setMargin(1e-4);
  for (int s : {-1, 1}) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(s * (0.5 * L + 0.5 * wall), 0, 0.5 * R));
    addStatic(world, end.get(), t, BodyInfo{nullptr, Material::Steel, mill_tag::end_wall, s > 0});
  }
  shapes_.push_back(std::move(end));

  // Bars: capsules along x (a segment swept by the bar radius), so the distance from a sphere
  // to a bar is computed exactly (the capsule is all margin). The segment stops one bar
  // radius short of each end wall so the capsule fits the mill.
  auto bar = std::make_unique<btCapsuleShapeX>(spec.bar_radius, L - 2.0 * spec.bar_radius);
  for (int i = 0; i < spec.bar_count; ++i) {
    btTransform t;
    t.setIdentity();
    bars_.push_back(
        addKinematic(world, bar.get(), t, BodyInfo{nullptr, Material::Steel, mill_tag::bar, i}));
  }
  shapes_.push_back(std::move(bar));
  for (int i = 0; i < spec.bar_count; ++i) {
    barMotions_.emplace_back(bars_[i], [spec = spec_, i](double t) {
      const Eigen::Vector2d c = spec.barCentre(i, t);
      Eigen::Isometry3d pose(Eigen::AngleAxisd(spec.barAngle(i, t), Eigen::Vector3d::UnitX()));
      pose.translation() = Eigen::Vector3d(0, c.x(), c.y());
      return pose;
    });
  }
  placeBars(startTime, world.timeStep());
}

Mill::~Mill() = default;

void Mill::placeBars(double t, double dt) {
  for (PrescribedMotion& m : barMotions_) m.place(t, dt);
}

void Mill::driveBars(double t) {
  // The bars are rigidly held by the end discs, so each turns with the rotor: its pose is a
  // rotation by the rotor angle about the mill axis. Bullet derives linear and angular
  // velocity from the pose change over the step, so a contact point sees omega x r.
  for (PrescribedMotion& m : barMotions_) m.drive(t);
}

}  // namespace rm
