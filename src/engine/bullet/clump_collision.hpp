// Contacts between a sphere clump (a btCompoundShape of spheres: a clumped ribbon) and the
// mill's trough and bars, computed directly per sphere.
//
// Bullet's generic compound algorithm wraps every child, recomputes the child's and the other
// body's AABB per child and dispatches a child algorithm, every step, for every pair. With
// ribbons of 392-784 spheres lying in the trough that bookkeeping was half of a kept-mode run.
// Here each sphere's gap to the trough (R - |(y,z)| - r) or to a bar (distance to the capsule's
// axis segment minus both radii) is one transform and a square root; each touching sphere gets
// its own persistent manifold, exactly as Bullet's compound algorithm would give it.
// Compounds with non-sphere children fall back to Bullet's algorithm.
#pragma once

class btCollisionConfiguration;
class btCollisionDispatcher;

namespace rm {

void registerClumpAlgorithms(btCollisionDispatcher& dispatcher,
                             btCollisionConfiguration& configuration);

}  // namespace rm
