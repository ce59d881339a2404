// The bonded-mill scene seen as a SceneSnapshot (read only): spheres coloured by fragment,
// the bars at their poses, the mill's walls.
#pragma once

#include <Eigen/Geometry>

#include "bonded_mill/bonded_mill.hpp"
#include "scene_snapshot.hpp"

namespace rm {

// The current state; spheres that left through the trough are not drawn. Fragment ids run
// over all ribbons (ribbon k's fragments after ribbon k-1's), so colours stay distinct.
SceneSnapshot bondedMillSnapshot(const BondedMillScene& scene);

// The mill and the release region above it.
Eigen::AlignedBox3d bondedMillViewBounds(const BondedMillSpec& spec);

}  // namespace rm
