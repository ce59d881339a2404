// The bonded-sphere ribbon (paper 2.2, Fig. 6): every sphere its own rigid body, one layer in
// square packing, beam bonds between neighbours in the layer (along the length and across the
// width, never diagonal).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/body_tag.hpp"
#include "engine/bond.hpp"

class btRigidBody;
class btSphereShape;

namespace rm {

class ParamSet;
class PhysicsWorld;

// Tag of every bonded-ribbon sphere (physics_world.hpp).
inline constexpr BodyTag kBondedSphereTag = 104;

struct BondedRibbonSpec {
  double sphere_radius = 0.9e-3;  // m (formula A; B: 0.45 mm)
  double length = 50e-3;          // m, cut length; spheres along it = round(length / 2r)
  double width = 20e-3;           // m (A 20 mm, B 26 mm); spheres across = round(width / 2r)
  double density = 4000.0;        // kg/m^3 (Table 2: A 4000, B 7000)

  int spheresLong() const;
  int spheresWide() const;
  double sphereMass() const;  // kg
  void registerParams(ParamSet& params, const std::string& prefix);
};

// The ribbon's bodies live in the world but belong to the ribbon: its destructor removes its
// bonds and spheres (which use its sphere shape), so the world must outlive it.
// Ribbon frame: x along the length, y across the width, z through the one layer; centred on
// `centre`, lying flat (z up in the world).
class BondedRibbon {
 public:
  BondedRibbon(PhysicsWorld& world, const BondedRibbonSpec& spec, const BondSpec& bond,
               const Eigen::Vector3d& centre, std::uint64_t seed);
  ~BondedRibbon();
  BondedRibbon(const BondedRibbon&) = delete;
  BondedRibbon& operator=(const BondedRibbon&) = delete;

  int sphereCount() const { return static_cast<int>(spheres_.size()); }
  btRigidBody* sphere(int i) const { return spheres_[i]; }
  // Sphere id of grid cell (along, across).
  int id(int along, int across) const { return along * spec_.spheresWide() + across; }
  Eigen::Vector3d position(int i) const;
  BondNetwork& bonds() { return *bonds_; }
  const BondNetwork& bonds() const { return *bonds_; }
  const BondedRibbonSpec& spec() const { return spec_; }
  int fragmentCount() const;
  // Initial sphere centres relative to the ribbon centre.
  static std::vector<Eigen::Vector3d> gridCentres(const BondedRibbonSpec& spec);

 private:
  PhysicsWorld& world_;
  BondedRibbonSpec spec_;
  std::unique_ptr<btSphereShape> shape_;
  std::vector<btRigidBody*> spheres_;
  std::unique_ptr<BondNetwork> bonds_;
};

}  // namespace rm
