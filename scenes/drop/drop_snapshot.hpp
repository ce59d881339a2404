// Read-only adapter: the drop test's live state as a SceneSnapshot for the shared renderer.
#pragma once

#include <Eigen/Geometry>

#include "scene_snapshot.hpp"

namespace rm {

class DropTestScene;
struct DropTestSpec;

// The current ribbon's spheres coloured by fragment, its intact bonds and those broken in the
// last 1 ms (marked), and the base under it as a thin box (its top face at z = 0). Empty of
// spheres once every ribbon has been dropped.
SceneSnapshot dropTestSnapshot(const DropTestScene& scene);
// The world box every frame shows: the ribbon at its impact angle, and lying flat after it,
// with a margin, and a slice of the base.
Eigen::AlignedBox3d dropTestViewBounds(const DropTestSpec& spec);

}  // namespace rm
