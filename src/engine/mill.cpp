#include "engine/mill.hpp"

#include <cmath>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "core/config.hpp"
#include "engine/bullet/trough_shape.hpp"
#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {

void MillSpec::registerParams(ParamSet& p, const std::string& prefix, double minBarTroughGap) {
  p.real(prefix + ".bar_radius", &bar_radius, "m", "bar radius (20 mm bars)", 1e-3, 0.1);
  p.real(prefix + ".bar_centre_radius", &bar_centre_radius, "m",
         "radius of the bar centres about the mill axis", 0.02, 2.0);
  p.real(prefix + ".bar_trough_gap", &bar_trough_gap, "m",
         "clearance between bar and trough (0 clumped mill, 1 mm bonded mill; the bonded mill "
         "needs it above 0)",
         minBarTroughGap, 0.05);
  p.real(prefix + ".length_to_diameter", &length_to_diameter, "-",
         "trough length over trough diameter", 0.2, 10.0);
  p.integer(prefix + ".bar_count", &bar_count, "-", "number of bars", 1, 12);
  p.real(prefix + ".speed_rpm", &speed_rpm, "rpm", "rotor speed", 1.0, 300.0);
  p.integer(prefix + ".direction", &direction, "-",
            "+1 counter-clockwise seen from +x (bar rises at +y), -1 clockwise; 0 is refused", -1,
            1);
  p.real(prefix + ".initial_phase_deg", &initial_phase_deg, "deg",
         "angle of bar 0 from +y towards +z at t = 0", -360.0, 360.0);
  // A derived key, so that unset it is written as a comment and a rigid mill's resolved
  // configuration keeps its keys (runs written before the key read the same).
  double key = 0;  // its unit, help and range; derive() rebinds it to the optional
  p.real(prefix + ".trough_stiffness", &key, "N/m",
         "per contact: the sieve mesh's local stiffness behind the trough, in series with each "
         "sphere's Hertz contact (0: rigid; contact.model hertz only; notes/bar-sweeps.md)",
         0.0, 1e12);
  p.derive(
      prefix + ".trough_stiffness", &trough_stiffness, [] { return 0.0; }, "a rigid trough (0)");
}

void MillSpec::validate(const std::string& prefix) const {
  if (direction != 1 && direction != -1) {
    throw std::invalid_argument(prefix + ".direction: " + std::to_string(direction) +
                                " is neither +1 (counter-clockwise) nor -1 (clockwise)");
  }
  if (!(bar_radius < bar_centre_radius)) {
    throw std::invalid_argument(prefix + ".bar_radius, " + prefix + ".bar_centre_radius: bars of " +
                                "radius " + formatReal(bar_radius) + " m on a circle of radius " +
                                formatReal(bar_centre_radius) +
                                " m reach the mill axis (the bar radius must be the smaller)");
  }
}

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
