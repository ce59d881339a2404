// The clumped-mill scene seen as a SceneSnapshot (read only: nothing here changes the scene).
#pragma once

#include <Eigen/Geometry>

#include "clumped_mill/clumped_mill.hpp"
#include "scene_snapshot.hpp"

namespace rm {

// The state at time t, t at or before scene.time(). For t within the last step this is the
// current state. An earlier t can only be a time the scene jumped over (skipIdleTime: no
// ribbon in the mill, only the bars turning), which is rebuilt exactly: the bars at their
// poses for t and only the ribbons released by t.
SceneSnapshot clumpedMillSnapshot(const ClumpedMillScene& scene, double t);

// The world box every frame shows: the mill and the feed region above it.
Eigen::AlignedBox3d clumpedMillViewBounds(const ClumpedMillSpec& spec);

MillGeometry millGeometry(const MillSpec& spec);
// Bar i at time t as mill.cpp poses it: a capsule stopping one bar radius short of each wall.
BarSnapshot barSnapshot(const MillSpec& spec, int i, double t);

}  // namespace rm
