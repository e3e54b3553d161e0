// The cost of contact reporting (PhysicsWorld::trackContacts: one manifold scan per step and the
// tracker's begin/end bookkeeping): a timed run replayed on the floor with reporting on and off,
// the difference per physics step, by phase. The replays alternate `repeats` times and the
// faster of each phase counts.
#pragma once

#include "feedsim/error.hpp"
#include "kit/floor.hpp"
#include "kit/timed_run.hpp"

namespace feedsim::bench {

struct ContactCost {
  FloorRun on, off;        // the replays with reporting on and off (fastest per phase)
  // µs per physics step that reporting adds in phase `name` (on - off), by wall-clock and CPU time.
  double us(const std::string& name) const { return on.phases.get(name).usPerStep() - off.phases.get(name).usPerStep(); }
  double cpuUs(const std::string& name) const {
    return on.phases.get(name).cpuUsPerStep() - off.phases.get(name).cpuUsPerStep();
  }
};
Result<ContactCost> measureContacts(const TimedRun& run, int repeats = 3);

}  // namespace feedsim::bench
