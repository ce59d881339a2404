// The feed: when, where and how each ribbon enters the mill (paper 2.1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace rm {

class ParamSet;
struct MillSpec;
struct RibbonSpec;

enum class ReleasePosition { Centre, Spread };
// Which way the ribbon's width (its 25 mm side) points while it falls long side vertical.
enum class ReleaseOrientation {
  WidthAlongAxis,   // width along the mill axis, as from rolls parallel to it: the bars meet
                    // the ribbon's 1.8 mm edge-on profile
  WidthAcrossAxis,  // width across the axis: the bars sweep the ribbon's 25 mm face
  RandomYaw         // uniformly random heading about the vertical
};

struct FeederSpec {
  int ribbon_count = 50;       // -
  double interval = 1.0;       // s between releases (1 ribbon/s)
  double initial_speed = 2.5;  // m/s, downward
  double clearance = 1e-3;     // m: lowest point of a new ribbon above the top of the mill
                               // (the bars' sweep reaches the side-wall top at zero gap)
  ReleasePosition position = ReleasePosition::Centre;
  ReleaseOrientation orientation = ReleaseOrientation::RandomYaw;
  // Each release time gets a uniform random delay within one bar-pass interval, so the bars'
  // phase at release is uniformly distributed. Without it a 1/s feed meets the bars at only 3
  // distinct phases at 50 or 65 rpm (3.33 and 4.33 passes per second).
  bool random_phase = true;
  double first_release = 0.0;  // s

  void registerParams(ParamSet& params, const std::string& prefix);
};

struct RibbonRelease {
  int index = 0;
  double time = 0;                                            // s
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();           // m, grid centre (= centre of mass)
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  // world from ribbon frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         // m/s
  double yaw_deg = 0;  // deg: heading of the ribbon's width from the mill axis (0: along)
};

// The release schedule, drawn from the seed; the same seed gives the same schedule.
std::vector<RibbonRelease> planReleases(const FeederSpec& feeder, const MillSpec& mill,
                                        const RibbonSpec& ribbon, std::uint64_t seed);

}  // namespace rm
