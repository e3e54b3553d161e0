// Contact tracking on a Bullet dispatcher (private to engine/src/physics): names the bodies of
// each manifold point (regions of region-meshes included), aggregates the points per named pair,
// and turns the step-to-step changes into begin/end events and per-pair summaries.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>

#include "feedsim/contacts.hpp"

namespace feedsim::physics {

// Name of a contact's side: the body, and the triangle index for triangle meshes (-1 otherwise).
// The reference must stay valid for the scan. Bodies of one contact group (the collision
// object's user index 2, > 0) are not paired with each other.
using ContactNamer = std::function<const std::string&(const btCollisionObject*, int triangle)>;

// The pairs touching now (closest points within 0.1 mm), one per pair, ascending (a, b);
// force = normal impulses / dt.
std::vector<Contact> scanContacts(btCollisionDispatcher& dispatcher, const ContactNamer& name, double dt);

class ContactTracker {
 public:
  // Compares the pairs touching after a step ending at `t` with those of the last step.
  void update(const std::vector<Contact>& now, double t, double dt);
  const std::vector<ContactEvent>& events() const { return events_; }
  std::vector<ContactPairSummary> summaries() const;

 private:
  struct Active {
    Contact last;
  };
  std::map<std::pair<std::string, std::string>, Active> active_;
  std::map<std::pair<std::string, std::string>, ContactPairSummary> summary_;
  std::vector<ContactEvent> events_;
};

}  // namespace feedsim::physics
