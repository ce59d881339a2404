// Body tags: which family a body belongs to.
#pragma once

namespace rm {

// A body's family, owned by whoever adds the body (as DEM-Engine's families): probes and
// output select bodies by tag, and the world never interprets it. Convention: 0-99 for a
// scene's own bodies, 100 and up for the engine's assemblies (the mill's parts in mill.hpp,
// the bonded ribbon's spheres in bonded_ribbon.hpp).
using BodyTag = int;
inline constexpr BodyTag kUntagged = -1;

}  // namespace rm
