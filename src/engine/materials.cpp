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

void InteractionSpec::registerParams(ParamSet& params, const std::string& prefix) {
  registerPair(params, prefix + ".ribbon_ribbon", ribbon_ribbon, "ribbon-ribbon");
  registerPair(params, prefix + ".ribbon_steel", ribbon_steel, "ribbon-steel");
}

}  // namespace rm
