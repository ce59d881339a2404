// The material and contact-pair tables (src/engine/materials.hpp).
#include <set>

#include <gtest/gtest.h>

#include "core/config.hpp"
#include "engine/materials.hpp"

namespace rm {
namespace {

TEST(Materials, PairTableIsSymmetricAndFull) {
  std::set<int> slots;
  for (Material a : {Material::Ribbon, Material::Steel}) {
    for (Material b : {Material::Ribbon, Material::Steel}) {
      EXPECT_EQ(InteractionSpec::slot(a, b), InteractionSpec::slot(b, a));
      slots.insert(InteractionSpec::slot(a, b));
    }
  }
  EXPECT_EQ(slots, (std::set<int>{0, 1, 2}));
  InteractionSpec c;
  c.pair(Material::Steel, Material::Ribbon).restitution = 0.7;
  EXPECT_EQ(c.pair(Material::Ribbon, Material::Steel).restitution, 0.7);
  EXPECT_EQ(c.pair(Material::Ribbon, Material::Ribbon).restitution, 0.3);  // Table 3
}

TEST(Materials, TableTwo) {
  EXPECT_EQ(materialProperties(Material::Steel).density, 7800.0);
  EXPECT_EQ(materialProperties(Material::Steel).shear_modulus, 182e9);
  EXPECT_DOUBLE_EQ(materialProperties(Material::Ribbon).youngsModulus(), 0.25e9);
}

TEST(Materials, PairKeysSetThePairs) {
  InteractionSpec c;
  ParamSet p;
  c.registerParams(p, "contact");
  p.readAssignment("contact.ribbon_steel.sliding_friction=0.2");
  p.apply();
  EXPECT_EQ(c.pair(Material::Steel, Material::Ribbon).sliding_friction, 0.2);
  EXPECT_EQ(c.pair(Material::Ribbon, Material::Ribbon).sliding_friction, 0.5);
}

}  // namespace
}  // namespace rm
