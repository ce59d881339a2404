// An independent computation of first impacts from geometry and kinematics alone.
//
// Until its first contact a ribbon is a rigid body in free fall (it is released without spin),
// and the bars follow their prescribed rotation; so the first contact is where the falling
// sphere grid first touches a moving bar cylinder, the trough or a wall. This module finds it
// by conservative advancement on the exact gap function, with no physics engine involved. The
// DEM is tested against it.
#pragma once

#include <vector>

#include "clumped_mill/first_impact.hpp"
#include "engine/feeder.hpp"
#include "engine/mill.hpp"
#include "engine/ribbon.hpp"

namespace rm {

struct KinematicOptions {
  double gravity = 9.81;        // m/s^2, downward
  double follow_time = 2.0;     // s after release; no contact by then is a miss
  double gap_tolerance = 1e-9;  // m: contact when the smallest gap falls below this
};

FirstImpact kinematicFirstImpact(const MillSpec& mill, const RibbonSpec& ribbon,
                                 const RibbonRelease& release, const KinematicOptions& options);

std::vector<FirstImpact> kinematicFirstImpacts(const MillSpec& mill, const RibbonSpec& ribbon,
                                               const std::vector<RibbonRelease>& releases,
                                               const KinematicOptions& options);

}  // namespace rm
