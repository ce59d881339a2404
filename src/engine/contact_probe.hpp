// Contact loads between tagged bodies, per step: what the bonded mill's Eq. 1 (force and sphere
// count per bar), the bend test's blade and the shear cell's lid all measure.
//
// Bullet's contacts are rigid and impulse-based: a contact's force is the impulse the solver
// applied in the step divided by dt. A sustained push (a blade pressing a ribbon, a bar
// sweeping fragments through the gap) gives a meaningful force that way; an impact spike
// grows as dt shrinks, so a probe of impacts must be read with its dt.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "engine/body_tag.hpp"

namespace rm {

class PhysicsWorld;

struct ContactReading {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, on the probed body, from its partners
  double normal_force = 0;                          // N, sum of the normal components (>= 0)
  int contacts = 0;  // partner bodies with a positive normal impulse this step
  // m, the partners' centres of mass weighted by the normal force each exerts (where, for
  // spheres, frictionless reactions act: along lines through the centres); zero if none.
  Eigen::Vector3d partner_centre = Eigen::Vector3d::Zero();
};

class ContactProbe {
 public:
  // Probes the bodies tagged `probed` (one reading per BodyInfo::index, 0..count-1) for their
  // contacts with bodies of any tag in `partners`.
  ContactProbe(BodyTag probed, std::vector<BodyTag> partners, int count);

  // Reads the contacts of the step the world just took (call after PhysicsWorld::step).
  void measure(const PhysicsWorld& world);
  const std::vector<ContactReading>& readings() const { return readings_; }
  const ContactReading& reading(int index) const { return readings_.at(index); }
  ContactReading total() const;  // over every probed body

 private:
  bool isPartner(BodyTag t) const;

  BodyTag probed_;
  std::vector<BodyTag> partners_;
  std::vector<ContactReading> readings_;
};

// One body's strongest contact in the step the world just took: a body touches something when
// the solver applied a normal impulse to one of its contact points (a speculative point with
// zero impulse is not a contact); of those, the point with the largest impulse.
struct StrongestContact {
  int index = -1;  // the body's BodyInfo::index
  BodyTag partner_tag = kUntagged;
  int partner_index = -1;                                      // the partner's BodyInfo::index
  Eigen::Vector3d point = Eigen::Vector3d::Zero();             // m, on the body (world frame)
  Eigen::Vector3d partner_velocity = Eigen::Vector3d::Zero();  // m/s, of the partner's surface
                                                               // at the point (zero if static)
  double impulse = 0;                                          // N s, that point's normal impulse
};

// The strongest contact of each body tagged `tag` whose index i has wanted[i] != 0 and that
// touched something in the last step (call after PhysicsWorld::step); one per body, in the
// order the bodies are first met in Bullet's manifolds. E.g. the clumped mill's first impacts.
std::vector<StrongestContact> strongestContacts(const PhysicsWorld& world, BodyTag tag,
                                                const std::vector<char>& wanted);

}  // namespace rm
