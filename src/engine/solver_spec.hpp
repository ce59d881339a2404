// The world's solver settings as plain data: how contacts are resolved (ContactModel) and the
// step, broadphase and threading choices (SolverSpec). Kept apart from physics_world.hpp, which
// includes Bullet, so that a scene's spec (scenes/<scene>/<scene>_spec.hpp) can hold a
// SolverSpec without Bullet's headers.
#pragma once

namespace rm {

// How the world resolves the contacts Bullet's collision detection finds.
enum class ContactModel {
  // Bullet's sequential-impulse solver: rigid contacts, restitution and friction as impulses,
  // integrated by Bullet (btDiscreteDynamicsWorld::stepSimulation). A contact's force is its
  // impulse over dt, so an impact's peak force grows as 1/dt.
  Rigid,
  // Penalty contacts: every manifold point Bullet's narrowphase reports with an overlap gets
  // the Hertz-Mindlin law of its pair (contact_law.hpp, EDEM's model), and the world
  // integrates the bodies itself (symplectic Euler); Bullet's solver and islands are not run.
  // A contact resolves over tens of steps (a Rayleigh or bond time step resolves it).
  Hertz,
};

struct SolverSpec {
  double time_step = 1e-4;  // s. Ribbons reach 4 m/s: 0.4 mm per step, under a quarter of a
                            // 1.8 mm sphere. At 2e-4 s sphere centres ended inside the bars.
  int iterations = 10;      // sequential-impulse iterations per step
  bool direct_clump_contacts = true;  // clump-trough and clump-bar contacts per sphere
                                      // (clump_collision.hpp) instead of Bullet's generic
                                      // compound algorithm; same contacts, 2-3x faster
  // m. 0: Bullet's dynamic-tree broadphase (btDbvtBroadphase). It fattens every proxy by a
  // fixed 5 cm (DBVT_BP_MARGIN, not settable), so every pair of mm spheres within 5 cm is
  // an overlapping pair: a 308-sphere bonded ribbon had all 47,000 pairs in the cache and
  // spent most of each step on empty manifolds. > 0: sweep-and-prune on exact AABBs
  // (btAxisSweep3) over the cube [-h, h]^3, for compact scenes (16-bit quantisation: 2h/65536
  // per level, 3 um for h = 0.1 m; at most 16384 bodies; bodies outside still work, slowly).
  double broadphase_half_extent = 0;
  // true: Bullet's default, every body's AABB also covers its pose predicted one step ahead
  // (an extra orientation integration per body and step, 6-8 % of a bonded bend-test step).
  // false: AABBs of the current pose only. Contacts are unchanged: AABBs are still padded by
  // the contact threshold, so no pair within it is missed; a pair may enter the broadphase
  // one step later. Only the prediction's other user, CCD, needs it (not enabled).
  bool swept_aabbs = true;
  // true: each step's orientation update evaluates Bullet's exponential map (a rotation by
  // |w| dt about w) from its series instead of sin and cos, exact to rounding while half the
  // angle is under 0.02 rad (w < 8,000 rad/s at 5 us; larger steps go to Bullet's own), turns
  // the basis matrix by the turn's matrix instead of going through a quaternion, and a body of
  // isotropic inertia (a sphere) skips the world inertia tensor's update, which is the same
  // diagonal whatever its orientation (physics_world.cpp). Every bonded scene sets it; results
  // differ from Bullet's path by rounding only. false: Bullet's integrateTransforms (the
  // clumped mill, whose validated figures were made with it).
  bool series_integration = false;
  ContactModel contact_model = ContactModel::Rigid;
  // Worker threads for the loops over bonds and contact points (OpenMP); 0: OpenMP's
  // default, every core unless OMP_NUM_THREADS is set. Forces are summed per body in a fixed
  // order, so results do not depend on it. 1 by default: on 2 cores the threaded loops gave
  // no wall-clock gain (bonded mill, bend tests: docs/speed.md) and twice the CPU time, and
  // independent runs (seeds, conditions, a campaign's cases) use the cores fully.
  int threads = 1;
  // m, Hertz only. > 0: each body's broadphase box is its exact one grown by this skin, and is
  // set again only once the body has moved out of it (LAMMPS's neighbour-list skin): a sphere
  // moving 5 um a step crosses a 0.2 r skin of 90 um every ~18 steps instead of updating
  // Bullet's sweep-and-prune every step. Pairs within the skin enter the pair cache and cost a
  // narrowphase test each step. 0: Bullet's update of every box every step.
  double aabb_skin = 0;
};

}  // namespace rm
