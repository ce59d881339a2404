#include "engine/materials.hpp"

#include "core/config.hpp"

namespace rm {

namespace {
void registerPair(ParamSet& params, const std::string& prefix, ContactPairSpec& pair,
                  const std::string& what) {
  params.real(prefix + ".restitution", &pair.restitution, "-",
              what + ": normal coefficient of restitution", 0.0, 1.0);
  params.real(prefix + ".sliding_friction", &pair.sliding_friction, "-",
              what + ": Coulomb sliding friction coefficient", 0.0, 10.0);
  params.real(prefix + ".rolling_friction", &pair.rolling_friction, "-",
              what + ": rolling friction coefficient (torque = mu_r R F_n)", 0.0, 1.0);
}
}  // namespace

const char* materialName(Material m) {
  return m == Material::Ribbon ? "ribbon" : "steel";
}

const MaterialSpec& materialProperties(Material m) {
  static const MaterialSpec ribbon{0.0, 0.1e9, 0.25};
  static const MaterialSpec steel{7800.0, 182e9, 0.25};
  return m == Material::Ribbon ? ribbon : steel;
}

void InteractionSpec::registerParams(ParamSet& params, const std::string& prefix) {
  // Only the pairs that can meet: steel parts never move freely, so steel-steel never does.
  for (Material a : {Material::Ribbon}) {
    for (Material b : {Material::Ribbon, Material::Steel}) {
      const std::string name = std::string(materialName(a)) + "_" + materialName(b);
      registerPair(params, prefix + "." + name, pair(a, b),
                   std::string(materialName(a)) + "-" + materialName(b));
    }
  }
}

}  // namespace rm
