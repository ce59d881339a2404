// Sieve size and longest dimension of sphere clusters against closed forms
// (pipeline/fragment_shape.hpp). r = 0.9 mm (formula A), centres 2r apart as in a ribbon.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "pipeline/fragment_shape.hpp"

namespace rm {
namespace {

constexpr double r = 0.9e-3;
constexpr double d = 2 * r;

// A flat grid of `along` x `across` x `layers` touching spheres.
std::vector<Eigen::Vector3d> grid(int along, int across, int layers = 1) {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < across; ++j)
      for (int k = 0; k < layers; ++k) c.emplace_back(i * d, j * d, k * d);
  return c;
}

// The search is refined to 1e-7 rad (fragment_shape.hpp): for fragments of a few cm the side
// is then exact to well under 1e-9 m; 1e-8 m leaves room for the golden-section's 1e-9 rad.
constexpr double kTol = 1e-8;

TEST(FragmentShape, OneSpherePassesItsDiameter) {
  const FragmentShape s = fragmentShape({Eigen::Vector3d(0.1, -0.2, 0.3)}, r);
  EXPECT_NEAR(s.sieve_size, 2 * r, kTol);
  EXPECT_NEAR(s.longest, 2 * r, 1e-15);
}

TEST(FragmentShape, ChainPassesEndOnWhateverItsDirection) {
  const Eigen::Vector3d dir = Eigen::Vector3d(0.3, -0.7, 0.5).normalized();
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 6; ++i) c.push_back(i * d * dir);
  const FragmentShape s = fragmentShape(c, r);
  EXPECT_NEAR(s.sieve_size, 2 * r, kTol);
  EXPECT_NEAR(s.longest, 6 * d, 1e-12);
  EXPECT_NEAR(std::fabs(s.passage.dot(dir)), 1.0, 1e-6);
}

// A flat strip n spheres wide passes along its length with its width across the square's
// diagonal: side = 2r + (n - 1) d / sqrt(2), below the second-largest dimension n d.
TEST(FragmentShape, FlatStripPassesDiagonally) {
  for (int across : {2, 3, 5}) {
    const FragmentShape s = fragmentShape(grid(12, across), r);
    EXPECT_NEAR(s.sieve_size, 2 * r + (across - 1) * d / std::sqrt(2.0), kTol) << across;
    EXPECT_LT(s.sieve_size, across * d);
    EXPECT_NEAR(s.longest, std::hypot(11 * d, (across - 1) * d) + 2 * r, 1e-12);
  }
  // Formula A: a strip two spheres wide passes the paper's 3.35 mm outlet sieve (3.07 mm).
  EXPECT_LT(fragmentShape(grid(20, 2), r).sieve_size, 3.35e-3);
  EXPECT_GT(fragmentShape(grid(20, 3), r).sieve_size, 3.35e-3);
}

// A square plate passes edge-on along one side, its side across the diagonal.
TEST(FragmentShape, SquarePlatePassesEdgeOnDiagonally) {
  const FragmentShape s = fragmentShape(grid(5, 5), r);
  EXPECT_NEAR(s.sieve_size, 2 * r + 4 * d / std::sqrt(2.0), kTol);
}

// A rod of 2 x 2 cross-section passes end-on, square to the aperture: side = d + 2r (its
// shadow's centres turned by 45 degrees span d sqrt(2) both ways, which needs more).
TEST(FragmentShape, SquareRodPassesEndOnSquare) {
  const FragmentShape s = fragmentShape(grid(2, 2, 9), r);
  EXPECT_NEAR(s.sieve_size, d + 2 * r, kTol);
}

TEST(FragmentShape, SameAnswerAfterARigidMotion) {
  Rng rng(11);
  std::vector<Eigen::Vector3d> blob;
  for (const Eigen::Vector3d& c : grid(6, 6)) {
    if (rng.uniform() < 0.6) blob.push_back(c);
  }
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> moved;
  for (const Eigen::Vector3d& c : blob) moved.push_back(R * c + Eigen::Vector3d(0.4, 1.0, -2.0));
  const FragmentShape a = fragmentShape(blob, r), b = fragmentShape(moved, r);
  EXPECT_NEAR(a.sieve_size, b.sieve_size, kTol);
  EXPECT_NEAR(a.longest, b.longest, 1e-12);
  // It never needs more than its smallest bounding-box face, nor less than one sphere.
  EXPECT_LE(a.sieve_size, 6 * d + kTol);
  EXPECT_GE(a.sieve_size, 2 * r - kTol);
}

TEST(FragmentShape, SievedFragmentCarriesMassAndSizes) {
  const Fragment f = sievedFragment(grid(12, 2), r, 3.5e-5);
  EXPECT_EQ(f.mass, 3.5e-5);
  EXPECT_NEAR(f.sieve_size, 2 * r + d / std::sqrt(2.0), kTol);
  EXPECT_GT(f.longest, f.sieve_size);
}

TEST(FragmentShape, RefusesAnEmptyClusterOrBadRadius) {
  EXPECT_THROW(fragmentShape({}, r), std::invalid_argument);
  EXPECT_THROW(fragmentShape({Eigen::Vector3d::Zero()}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rm
