#include "clumped_mill/kinematic_first_impact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rm {
namespace {

struct Gap {
  double gap = std::numeric_limits<double>::infinity();  // m
  Partner partner = Partner::None;
  int index = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// Smallest gap between any sphere of the grid (centres c, radius r) and the mill at time t.
Gap smallestGap(const MillSpec& mill, const std::vector<Eigen::Vector3d>& c, double r, double t) {
  const double R = mill.troughRadius();
  const double halfL = 0.5 * mill.length();
  const double segmentHalf = halfL - mill.bar_radius;  // bar capsule's segment half length
  Gap best;
  auto consider = [&](double g, Partner p, int index, const Eigen::Vector3d& point) {
    if (g < best.gap) best = Gap{g, p, index, point};
  };
  std::vector<Eigen::Vector2d> bars(mill.bar_count);
  for (int i = 0; i < mill.bar_count; ++i) bars[i] = mill.barCentre(i, t);
  for (const auto& s : c) {
    // Bars: distance from the sphere centre to the bar's axis segment, minus both radii.
    for (int i = 0; i < mill.bar_count; ++i) {
      const double xs = std::clamp(s.x(), -segmentHalf, segmentHalf);
      const Eigen::Vector3d axisPoint(xs, bars[i].x(), bars[i].y());
      const Eigen::Vector3d d = axisPoint - s;
      const double dist = d.norm();
      consider(dist - mill.bar_radius - r, Partner::Bar, i, s + r * d / dist);
    }
    const Eigen::Vector2d yz(s.y(), s.z());
    if (s.z() < 0.0) {  // trough: half cylinder below the axis plane
      const double rho = yz.norm();
      const Eigen::Vector2d out = rho > 0 ? Eigen::Vector2d(yz / rho) : Eigen::Vector2d(0, -1);
      consider(R - r - rho, Partner::Trough, -1, s + r * Eigen::Vector3d(0, out.x(), out.y()));
    } else {  // side walls above it
      const int side = s.y() >= 0 ? 1 : 0;
      consider(R - r - std::abs(s.y()), Partner::SideWall, side,
               s + r * Eigen::Vector3d(0, side ? 1 : -1, 0));
    }
    const int end = s.x() >= 0 ? 1 : 0;
    consider(halfL - r - std::abs(s.x()), Partner::EndWall, end,
             s + r * Eigen::Vector3d(end ? 1 : -1, 0, 0));
  }
  return best;
}

}  // namespace

FirstImpact kinematicFirstImpact(const MillSpec& mill, const RibbonSpec& ribbon,
                                 const RibbonRelease& release, const KinematicOptions& o) {
  FirstImpact rec;
  rec.ribbon = release.index;
  rec.release_time = release.time;
  rec.release_y = release.centre.y();
  rec.yaw_deg = release.yaw_deg;
  const double r = ribbon.sphere_radius;
  std::vector<Eigen::Vector3d> local;
  for (const auto& p : ribbon.centres()) local.push_back(release.orientation * p);
  const Eigen::Vector3d g(0, 0, -o.gravity);
  const double barAxisSpeed = std::abs(mill.angularSpeed()) * mill.bar_centre_radius;

  std::vector<Eigen::Vector3d> c(local.size());
  double tau = 0.0;  // time since release
  for (int iteration = 0; iteration < 10'000'000; ++iteration) {
    const Eigen::Vector3d shift = release.velocity * tau + 0.5 * g * tau * tau;
    for (std::size_t k = 0; k < local.size(); ++k) c[k] = release.centre + local[k] + shift;
    const Gap gap = smallestGap(mill, c, r, release.time + tau);
    if (gap.gap < o.gap_tolerance) {
      rec.hit = true;
      rec.time = release.time + tau;
      rec.partner = gap.partner;
      rec.partner_index = gap.index;
      rec.point = gap.point;
      rec.zone = gap.point.z() > 0.0 ? Zone::Top : Zone::Bottom;
      rec.velocity = release.velocity + g * tau;
      rec.speed = rec.velocity.norm();
      if (gap.partner == Partner::Bar) {
        rec.partner_speed =
            std::abs(mill.angularSpeed()) * Eigen::Vector2d(gap.point.y(), gap.point.z()).norm();
      }
      return rec;
    }
    // Conservative advancement: over the next dtau no gap shrinks faster than the ribbon's
    // largest speed in that interval, bounded by |v0| + g (tau + dtau), plus the speed of the
    // bars' axes. Advancing by the dtau that solves dtau * bound(dtau) = gap never steps past a
    // contact: g dtau^2 + B dtau - gap = 0.
    const double B = release.velocity.norm() + o.gravity * tau + barAxisSpeed;
    double dtau = o.gravity > 0
                      ? (-B + std::sqrt(B * B + 4.0 * o.gravity * gap.gap)) / (2.0 * o.gravity)
                      : gap.gap / B;
    dtau = std::max(dtau, 1e-12);
    tau += dtau;
    if (tau > o.follow_time) break;
  }
  return rec;  // a miss
}

std::vector<FirstImpact> kinematicFirstImpacts(const MillSpec& mill, const RibbonSpec& ribbon,
                                               const std::vector<RibbonRelease>& releases,
                                               const KinematicOptions& options) {
  std::vector<FirstImpact> out;
  out.reserve(releases.size());
  for (const auto& r : releases) out.push_back(kinematicFirstImpact(mill, ribbon, r, options));
  return out;
}

}  // namespace rm
