// Contact tracking on a Bullet dispatcher (private to engine/src/physics): names the bodies of
// each manifold point (regions of region-meshes included), aggregates the points per named pair,
// and turns the step-to-step changes into begin/end events, sensor-style forces (contacts.hpp)
// and per-pair summaries.
#pragma once

#include <deque>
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

// Closest points this near count as touching (m).
constexpr double kTouching = 1e-4;

// Every named pair with a point touching or a normal impulse in the last step, one per pair,
// ascending (a, b): impulse = the step's normal impulses summed over all its points (N s), the
// deepest point, depth = -(closest distance) (a pair with only speculative points has depth <=
// -kTouching); force = impulse / dt (one step's force; the tracker replaces it). `manifolds`: the
// world's manifolds not within one contact group (GroupDispatcher::crossGroupManifolds).
std::vector<Contact> scanContacts(const std::vector<btPersistentManifold*>& manifolds, const ContactNamer& name, double dt);

// True when a scanned pair is touching (not only a speculative point with an impulse).
inline bool touching(const Contact& c) { return c.depth > -kTouching; }

class ContactTracker {
 public:
  // sensor_period: the force sensor's sampling period (s) over which impulses are averaged.
  explicit ContactTracker(double sensor_period = 0.01) : period_(sensor_period) {}

  // After a step of `dt` ending at `t`: `scanned` (scanContacts) becomes the touching pairs with
  // their sensor-style force (returned), events and summaries, and the peaks since takePeaks().
  std::vector<Contact> update(std::vector<Contact> scanned, double t, double dt);
  const std::vector<ContactEvent>& events() const { return events_; }
  std::vector<ContactPairSummary> summaries() const;
  // Every pair that touched in a step since the last call, each at the step of its largest
  // sensor-style force (force = that force, impulse = its largest one-step impulse since the last
  // call), ascending (a, b); resets.
  std::vector<Contact> takePeaks();

 private:
  using Key = std::pair<std::string, std::string>;
  struct Window {
    std::deque<std::pair<double, double>> steps;  // {step end time (s), the pair's normal impulse (N s)}
  };
  double period_;
  std::map<Key, Window> windows_;   // pairs with an impulse within the last sensor period
  std::map<Key, Contact> active_;   // touching after the last step, as then
  std::map<Key, Contact> peaks_;    // since takePeaks()
  std::map<Key, ContactPairSummary> summary_;
  std::vector<ContactEvent> events_;
};

}  // namespace feedsim::physics
