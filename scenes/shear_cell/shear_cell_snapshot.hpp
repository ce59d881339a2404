// Read-only adapter: the shear cell's live state as a SceneSnapshot for the shared renderer.
//
// The renderer's views look along the mill's axes; none looks down a vertical axis. So the
// snapshot turns the cell: cell (x, y, z) is drawn at (x, -z, y), and the renderer's `side`
// view (from -y) then looks straight down the cell's axis, cell x to the right, cell y up.
// VTK files written from it are in the same turned frame.
#pragma once

#include <Eigen/Geometry>

#include "scene_snapshot.hpp"

namespace rm {

class ShearCellScene;
struct ShearCellSpec;

// Spheres still in the cell coloured by fragment, their bonds, and the base's ridges (turned
// with the base) as bars. The lid is not drawn: it would hide the layer.
SceneSnapshot shearCellSnapshot(const ShearCellScene& scene);
// The whole annulus, in the snapshot's frame.
Eigen::AlignedBox3d shearCellViewBounds(const ShearCellSpec& spec);

}  // namespace rm
