// A bonded ribbon drawn into a SceneSnapshot (read only): its spheres coloured by fragment and
// its bonds, the broken ones marked. What the bonded scenes' snapshot adapters share (bend test,
// drop test, shear cell, bonded mill).
#pragma once

#include <functional>
#include <vector>

#include "scene_snapshot.hpp"

namespace rm {

class BondedRibbon;

// An empty snapshot at `time` (s) whose sphere groups are fragments.
SceneSnapshot fragmentSnapshot(double time);

// What drawRibbonSpheres drew of one ribbon.
struct DrawnRibbon {
  int fragments = 0;       // the ribbon's fragments: groups groupBase .. groupBase + fragments - 1
  std::vector<int> index;  // per sphere of the ribbon, its index in s.spheres (-1: left out)
};

// Adds `ribbon`'s spheres of radius `radius` (m) to s.spheres at their centres and velocities,
// each in the group of its fragment's id plus `groupBase` (so several ribbons' fragments keep
// distinct colours), leaving out sphere i where `left(i)` (gone from the scene).
DrawnRibbon drawRibbonSpheres(SceneSnapshot& s, const BondedRibbon& ribbon, double radius,
                              int groupBase = 0, const std::function<bool(int)>& left = {});

// Adds `ribbon`'s bonds between spheres drawn (`drawn` from drawRibbonSpheres), broken ones
// marked, leaving out bond b where `hide(b)`.
void drawRibbonBonds(SceneSnapshot& s, const BondedRibbon& ribbon, const DrawnRibbon& drawn,
                     const std::function<bool(int)>& hide = {});

}  // namespace rm
