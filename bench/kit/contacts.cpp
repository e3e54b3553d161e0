#include "kit/contacts.hpp"

namespace feedsim::bench {

Result<ContactCost> measureContacts(const TimedRun& run, int repeats) {
  ContactCost c;
  for (int i = 0; i < repeats; ++i) {
    for (bool on : {false, true}) {
      auto r = replayFloor(run, on);
      if (!r) return r.error();
      FloorRun& best = on ? c.on : c.off;
      if (i == 0) best = std::move(r.value());
      else best.phases.keepFaster(r->phases);
    }
  }
  return c;
}

}  // namespace feedsim::bench
