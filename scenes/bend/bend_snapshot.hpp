// Read-only adapter: the bend test's live state as a SceneSnapshot for the shared renderer.
#pragma once

#include <Eigen/Geometry>

#include "scene_snapshot.hpp"

namespace rm {

class BendTestScene;
struct BendTestSpec;

// Spheres coloured by fragment, intact bonds and broken ones (marked), the two supports as
// bars across the ribbon, the blade as a box.
SceneSnapshot bendTestSnapshot(const BendTestScene& scene);
// The world box every frame of a test shows: the ribbon's length with margin, the supports
// and the blade's face.
Eigen::AlignedBox3d bendTestViewBounds(const BendTestSpec& spec);

}  // namespace rm
