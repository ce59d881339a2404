#include "pipeline/fragment_shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rm {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Convex hull of a point set (Andrew's monotone chain). Ranges along any direction are those
// of the hull, so the in-plane search only visits its vertices.
std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Range of the points along (cos t, sin t).
double range(const std::vector<Vec2>& h, double t) {
  const double c = std::cos(t), s = std::sin(t);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& q : h) {
    const double x = c * q.x() + s * q.y();
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi - lo;
}

// Side of the square (turned by t) that holds the centres' shadow.
double squareAt(const std::vector<Vec2>& h, double t) {
  return std::max(range(h, t), range(h, t + 0.5 * std::numbers::pi));
}

// Smallest such square over t in [0, pi/2): 2-degree samples, then a golden-section search in
// the bracket around the best sample. The function is a maximum of two sinusoid pieces per hull
// edge pair, smooth or with one kink between samples this close, so the bracket holds one
// minimum.
double smallestSquare(const std::vector<Vec2>& h) {
  const double quarter = 0.5 * std::numbers::pi;
  const int n = 45;
  const double step = quarter / n;
  int best = 0;
  double bestSide = squareAt(h, 0);
  for (int i = 1; i < n; ++i) {
    const double s = squareAt(h, i * step);
    if (s < bestSide) bestSide = s, best = i;
  }
  double a = (best - 1) * step, b = (best + 1) * step;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = squareAt(h, c), fd = squareAt(h, d);
  while (b - a > 1e-9) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = squareAt(h, c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = squareAt(h, d);
    }
  }
  return std::min({bestSide, fc, fd});
}

struct Plane {
  Vec3 u, v;  // orthonormal, normal to the travel direction
};
Plane planeNormalTo(const Vec3& d) {
  const Vec3 helper = std::fabs(d.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 u = helper.cross(d).normalized();
  return {u, d.cross(u)};
}

// Side of the smallest square holding the centres' shadow along travel direction d (unit).
double shadowSquare(const std::vector<Vec3>& centres, const Vec3& d) {
  const Plane p = planeNormalTo(d);
  std::vector<Vec2> q;
  q.reserve(centres.size());
  for (const Vec3& c : centres) q.emplace_back(c.dot(p.u), c.dot(p.v));
  return smallestSquare(convexHull(std::move(q)));
}

// Local pattern search from d over small turns towards the plane's two axes, from `step` rad
// down to 1e-7 rad (at most 4000 moves; a search from a lattice point needs about 100).
Vec3 refine(const std::vector<Vec3>& centres, Vec3 d, double step, double* side) {
  double best = shadowSquare(centres, d);
  for (int moves = 0; step > 1e-7 && moves < 4000; ++moves) {
    bool moved = false;
    const Plane p = planeNormalTo(d);
    const Vec3 axes[4] = {p.u, -p.u, p.v, -p.v};
    for (const Vec3& axis : axes) {
      const Vec3 trial = (d + std::tan(step) * axis).normalized();
      const double s = shadowSquare(centres, trial);
      // Only a real gain counts: rounding noise at the optimum would otherwise keep the
      // search stepping at the same size.
      if (s < best * (1.0 - 1e-12)) {
        best = s, d = trial, moved = true;
        break;
      }
    }
    if (!moved) step *= 0.5;
  }
  *side = best;
  return d;
}

}  // namespace

FragmentShape fragmentShape(const std::vector<Vec3>& centres, double radius) {
  if (centres.empty()) throw std::invalid_argument("fragmentShape: no spheres");
  if (!(radius > 0)) throw std::invalid_argument("fragmentShape: radius must be positive");
  FragmentShape shape;

  // The cluster's extent in direction n is max over pairs of (c_i - c_j).n + 2r, so its largest
  // extent is the largest centre distance plus 2r.
  double far2 = 0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    for (std::size_t j = i + 1; j < centres.size(); ++j) {
      far2 = std::max(far2, (centres[i] - centres[j]).squaredNorm());
    }
  }
  shape.longest = std::sqrt(far2) + 2 * radius;

  // Candidate travel directions: the cluster's principal axes (a strip passes along its
  // length), the coordinate axes, and 600 near-uniform directions on a half sphere (d and -d
  // cast the same shadow; Fibonacci lattice, spacing about 0.1 rad).
  Vec3 mean = Vec3::Zero();
  for (const Vec3& c : centres) mean += c / static_cast<double>(centres.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& c : centres) cov += (c - mean) * (c - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  std::vector<Vec3> candidates = {eig.eigenvectors().col(0),
                                  eig.eigenvectors().col(1),
                                  eig.eigenvectors().col(2),
                                  Vec3::UnitX(),
                                  Vec3::UnitY(),
                                  Vec3::UnitZ()};
  const int lattice = 600;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < lattice; ++i) {
    const double z = (i + 0.5) / lattice;
    const double rho = std::sqrt(1.0 - z * z);
    candidates.emplace_back(rho * std::cos(i * golden), rho * std::sin(i * golden), z);
  }
  std::vector<std::pair<double, int>> scored;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    scored.emplace_back(shadowSquare(centres, candidates[i]), i);
  }
  // Refine the six best starts: the global minimum lies within one lattice spacing of one of
  // them, and separate starts guard against two nearby local minima.
  std::sort(scored.begin(), scored.end());
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < std::min<int>(6, scored.size()); ++k) {
    double side = 0;
    const Vec3 d = refine(centres, candidates[scored[k].second], 0.1, &side);
    if (side < best) best = side, shape.passage = d;
  }
  shape.sieve_size = best + 2 * radius;
  return shape;
}

Fragment sievedFragment(const std::vector<Vec3>& centres, double radius, double mass) {
  const FragmentShape s = fragmentShape(centres, radius);
  Fragment f;
  f.mass = mass;
  f.sieve_size = s.sieve_size;
  f.longest = s.longest;
  return f;
}

}  // namespace rm
