// The bonded-sphere ribbon (paper 2.2, Fig. 6): every sphere its own rigid body, one layer in
// square packing, beam bonds between neighbours in the layer (along the length and across the
// width, never diagonal).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "engine/body.hpp"
#include "engine/body_tag.hpp"
#include "engine/bond.hpp"
#include "engine/ribbon.hpp"

class btSphereShape;

namespace rm {

class ParamSet;
class PhysicsWorld;

// Tag of every bonded-ribbon sphere (physics_world.hpp).
inline constexpr BodyTag kBondedSphereTag = 104;

// The ribbon's bodies live in the world but belong to the ribbon: its destructor removes its
// bonds and spheres (which use its sphere shape), so the world must outlive it.
// It is placed at any pose (world from the ribbon frame of ribbon.hpp, origin at the grid
// centre) moving as one rigid body: each sphere gets v + omega x (its offset from the centre).
// Bond strengths are drawn from `seed` in creation order (along the length, then across, in
// sphere order), so the same seed gives the same ribbon wherever it is placed.
class BondedRibbon {
 public:
  BondedRibbon(PhysicsWorld& world, const RibbonSpec& spec, const BondSpec& bond,
               const Eigen::Isometry3d& pose, std::uint64_t seed,
               const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
               const Eigen::Vector3d& angularVelocity = Eigen::Vector3d::Zero());
  ~BondedRibbon();
  BondedRibbon(const BondedRibbon&) = delete;
  BondedRibbon& operator=(const BondedRibbon&) = delete;

  int sphereCount() const { return static_cast<int>(spheres_.size()); }
  Body* sphere(int i) const { return spheres_[i]; }
  // Sphere id of grid cell (along, across).
  int id(int along, int across) const { return along * spec_.spheresWide() + across; }
  Eigen::Vector3d position(int i) const;
  BondNetwork& bonds() { return *bonds_; }
  const BondNetwork& bonds() const { return *bonds_; }
  const RibbonSpec& spec() const { return spec_; }
  int fragmentCount() const;

 private:
  PhysicsWorld& world_;
  RibbonSpec spec_;
  std::unique_ptr<btSphereShape> shape_;
  std::vector<Body*> spheres_;
  std::unique_ptr<BondNetwork> bonds_;
};

// The bonds of several ribbons together, as the energy audit (world_health.hpp) books them.
struct BondTally {
  double energy = 0;  // J, held by the live bonds plus what the broken ones held at breakage
  int broken = 0;     // bonds broken so far
  int total = 0;      // bonds made
};
BondTally tallyBonds(const std::vector<std::unique_ptr<BondedRibbon>>& ribbons);

}  // namespace rm
