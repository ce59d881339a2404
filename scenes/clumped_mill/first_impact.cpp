#include "clumped_mill/first_impact.hpp"

#include "engine/contact_probe.hpp"
#include "engine/mill.hpp"

namespace rm {

const char* partnerName(Partner p) {
  switch (p) {
    case Partner::None:
      return "none";
    case Partner::Bar:
      return "bar";
    case Partner::Trough:
      return "trough";
    case Partner::EndWall:
      return "end_wall";
    case Partner::SideWall:
      return "side_wall";
    case Partner::Ribbon:
      return "ribbon";
  }
  return "?";
}

const char* zoneName(Zone z) {
  return z == Zone::Top ? "top" : "bottom";
}

namespace {
Partner partnerOf(BodyTag t) {
  if (t == mill_tag::bar) return Partner::Bar;
  if (t == mill_tag::trough) return Partner::Trough;
  if (t == mill_tag::end_wall) return Partner::EndWall;
  if (t == mill_tag::side_wall) return Partner::SideWall;
  if (t == kClumpTag) return Partner::Ribbon;
  return Partner::None;
}
}  // namespace

std::vector<ContactHit> scanRibbonContacts(const PhysicsWorld& world,
                                           const std::vector<char>& wanted) {
  std::vector<ContactHit> hits;
  for (const StrongestContact& c : strongestContacts(world, kClumpTag, wanted)) {
    ContactHit h;
    h.ribbon = c.index;
    h.partner = partnerOf(c.partner_tag);
    h.partner_index = c.partner_index;
    h.point = c.point;
    h.partner_velocity = c.partner_velocity;
    h.impulse = c.impulse;
    hits.push_back(h);
  }
  return hits;
}

}  // namespace rm
