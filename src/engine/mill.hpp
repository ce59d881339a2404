// The rotary bar mill (paper 2, 2.1, 2.4; Figs 1 and 4).
//
// World frame: x along the mill axis, z up, y across; the mill axis is the x axis. The trough
// is the lower half of a cylinder of radius R_t about the axis, closed by flat end walls at
// x = +-L/2, with vertical side walls at y = +-R_t rising from the axis plane to z = R_t.
// Four bars of radius r_bar, parallel to the axis at radius r_b, turn about the axis.
#pragma once

#include <array>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "engine/body.hpp"
#include "engine/body_tag.hpp"
#include "engine/prescribed_motion.hpp"

class btCollisionShape;

namespace rm {

// Tags of the mill's bodies (physics_world.hpp); `index` is the bar number, or 0/1 for the
// wall at -/+ (end walls along the axis, side walls across it).
namespace mill_tag {
inline constexpr BodyTag trough = 100;
inline constexpr BodyTag side_wall = 101;
inline constexpr BodyTag end_wall = 102;
inline constexpr BodyTag bar = 103;
}  // namespace mill_tag

class ParamSet;
class PhysicsWorld;

struct MillSpec {
  double bar_radius = 0.010;         // m (20 mm bars)
  double bar_centre_radius = 0.175;  // m: 0.92 m/s at 50 rpm and 1.19 m/s at 65 rpm
  double bar_trough_gap = 0.0;       // m: 0 for the clumped mill, 1e-3 for the bonded mill
  double length_to_diameter = 1.89;  // -, trough length over trough diameter
  int bar_count = 4;                 // -
  double speed_rpm = 50.0;           // rpm
  int direction = 1;                 // +1: counter-clockwise seen from +x (bars rise at +y)
  double initial_phase_deg = 45.0;   // deg: angle of bar 0 from +y at t = 0
  // N/m, per contact: the trough's backing (BodyInfo::backing_stiffness), the sieve mesh giving
  // under each sphere that presses it, in series with the sphere's Hertz contact
  // (contact_law.hpp). The paper's mesh is pushed away from the bars by its load (section 2);
  // the local stiffness of a woven mesh of its size is estimated in notes/bar-sweeps.md ("A
  // compliant trough"). Unset or 0: rigid, as before the key (an unset key is written as a
  // comment, so a rigid mill's config.yaml is what it was). Hertz contacts only.
  std::optional<double> trough_stiffness = std::nullopt;
  double troughStiffness() const { return trough_stiffness.value_or(0.0); }  // N/m, 0 rigid

  double troughRadius() const { return bar_centre_radius + bar_radius + bar_trough_gap; }  // m
  double length() const { return length_to_diameter * 2.0 * troughRadius(); }              // m
  double angularSpeed() const { return direction * speed_rpm * 2.0 * std::numbers::pi / 60.0; }
  double barSpeed() const { return std::abs(angularSpeed()) * bar_centre_radius; }  // m/s
  double barPassInterval() const { return 60.0 / (bar_count * speed_rpm); }         // s
  // Angle of bar i's centre in the y-z plane, from +y towards +z, at time t (rad).
  double barAngle(int i, double t) const {
    return initial_phase_deg * std::numbers::pi / 180.0 + angularSpeed() * t +
           i * 2.0 * std::numbers::pi / bar_count;
  }
  // Bar i's centre line in the y-z plane at time t (m).
  Eigen::Vector2d barCentre(int i, double t) const {
    const double a = barAngle(i, t);
    return bar_centre_radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  // The two ends of bar i's axis segment at time t (m): the bar is a capsule along the mill
  // axis (x) whose caps stop one bar radius short of each end wall, as the Mill makes it.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> barAxis(int i, double t) const {
    const Eigen::Vector2d c = barCentre(i, t);
    const double x = 0.5 * length() - bar_radius;
    return {Eigen::Vector3d(-x, c.x(), c.y()), Eigen::Vector3d(x, c.x(), c.y())};
  }
  // `minBarTroughGap` is the smallest gap the scene accepts, printed as the key's range (the
  // bonded mill's Eq. 2 divides by the gap: it passes a positive one).
  void registerParams(ParamSet& params, const std::string& prefix, double minBarTroughGap = 0.0);
  // Checks what the keys' ranges cannot say (a direction of 0; bars reaching the axis);
  // throws std::invalid_argument naming the keys. (A trough stiffness under rigid contacts is
  // refused where the world is known: the Mill's constructor, and clumped_mill's validate.)
  void validate(const std::string& prefix) const;
};

// The mill's bodies in a world; drives the bars.
class Mill {
 public:
  // Throws std::invalid_argument for a spec validate() refuses, or a nonzero trough stiffness
  // in a world without Hertz contacts (Bullet's rigid solver has no backing).
  Mill(const MillSpec& spec, PhysicsWorld& world, double startTime);  // bars placed at startTime
  ~Mill();
  Mill(const Mill&) = delete;
  Mill& operator=(const Mill&) = delete;

  // Places every bar at its pose for time t, the START of the coming step, so that contacts
  // are found between ribbons and bars at the same instant. Bullet derives each bar's velocity
  // from the pose one step earlier: the rotor's speed, with its direction half a step old
  // (omega dt / 2 = 3e-4 rad at 65 rpm and 1e-4 s).
  //
  // (Setting the end-of-step pose instead, the usual Bullet idiom, tests ribbons at t against
  // bars at t + dt: a ribbon meeting the receding side of a bar then touched it up to 3.6 steps
  // later than the kinematics say.)
  void driveBars(double t);
  // Puts every bar at its pose for time t, with the velocity of the rotor implied by a pose at
  // t - dt (at construction and after a jump in time).
  void placeBars(double t, double dt);
  const MillSpec& spec() const { return spec_; }
  const std::vector<Body*>& bars() const { return bars_; }

 private:
  MillSpec spec_;
  PhysicsWorld& world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<Body*> bars_;
  std::vector<PrescribedMotion> barMotions_;
};

}  // namespace rm
