// How the two mill scenes (clumped and bonded) say why a run went unstable when the health
// check (engine/world_health.hpp) finds a body gone wrong: the same words for both, so a
// reader of either summary's status_message sees the same sentence. Header-only, so
// scene_common's sources are unchanged.
#pragma once

#include <sstream>
#include <string>

#include "engine/world_health.hpp"

namespace rm {

// "<body> escaped the mill at t = <time> s, centre (x, y, z) m", or "... has a non-finite
// state ..." for a non-finite one; `body` names it ("ribbon 3"), `time` in s.
inline std::string millFaultMessage(const std::string& body, const BodyFault& fault, double time) {
  std::ostringstream msg;
  msg << body << (fault.finite ? " escaped the mill" : " has a non-finite state")
      << " at t = " << time << " s, centre (" << fault.position.x() << ", " << fault.position.y()
      << ", " << fault.position.z() << ") m";
  return msg.str();
}

}  // namespace rm
