// First-impact records and the probe that finds them among the world's contacts.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/body_tag.hpp"

namespace rm {

class PhysicsWorld;

// Tag of the clumped ribbons (physics_world.hpp); their index is the ribbon id.
inline constexpr BodyTag kClumpTag = 1;

enum class Partner { None, Bar, Trough, EndWall, SideWall, Ribbon };
enum class Zone { Top, Bottom };  // contact point above / below the mill's horizontal axis plane

const char* partnerName(Partner p);
const char* zoneName(Zone z);

struct FirstImpact {
  int ribbon = -1;
  double release_time = 0;  // s
  double release_y = 0;     // m, lateral position at release
  double yaw_deg = 0;       // deg, heading of the width from the mill axis
  bool hit = false;         // false: no contact within the scene's follow time
  double time = 0;          // s, end of the first step with a contact impulse (resolution dt)
  Partner partner = Partner::None;
  int partner_index = -1;  // bar number, other ribbon's id, wall side (0 -, 1 +)
  Zone zone = Zone::Bottom;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     // m, contact point (world)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, centre-of-mass velocity before
  double speed = 0;                                    // m/s, |velocity|
  double partner_speed = 0;  // m/s, speed of the partner's surface at the contact point
};

// Candidate contact for one ribbon found in this step's contacts.
struct ContactHit {
  int ribbon = -1;
  Partner partner = Partner::None;
  int partner_index = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d partner_velocity = Eigen::Vector3d::Zero();
  double impulse = 0;  // N s, the largest normal impulse between the two bodies this step
};

// Every ribbon's strongest contact in the last step: a ribbon touches something when the
// solver applied a normal impulse to one of its contact points (a speculative point with
// zero impulse is not a contact). Only ribbons with wanted[id] != 0 are reported.
// (engine/contact_probe.hpp: strongestContacts.)
std::vector<ContactHit> scanRibbonContacts(const PhysicsWorld& world,
                                           const std::vector<char>& wanted);

}  // namespace rm
