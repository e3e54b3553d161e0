// Wall time and physics steps per phase of a run (a phase is a sequencer state: "idle",
// "to_plate", "scoop", ...), in the order the phases were first seen.
#pragma once

#include <string>
#include <vector>

namespace feedsim::bench {

struct PhaseTime {
  std::string name;
  long long steps = 0;   // physics steps
  double wall_s = 0.0;   // wall-clock time (s)
  double cpu_s = 0.0;    // this thread's CPU time (s)
  double usPerStep() const { return steps > 0 ? 1e6 * wall_s / static_cast<double>(steps) : 0.0; }     // wall
  double cpuUsPerStep() const { return steps > 0 ? 1e6 * cpu_s / static_cast<double>(steps) : 0.0; }  // CPU
};

class PhaseTable {
 public:
  // Index of phase `name`, added (empty) when new.
  int index(const std::string& name);
  void add(int phase, long long steps, double wall_s, double cpu_s);
  const std::vector<PhaseTime>& phases() const { return phases_; }
  // The phase named `name`, or an empty one of that name.
  PhaseTime get(const std::string& name) const;
  // Every phase summed, named `name`.
  PhaseTime total(const std::string& name = "total") const;
  // Per phase, the smaller wall and CPU times of this table and `other` (repeated runs).
  void keepFaster(const PhaseTable& other);

 private:
  std::vector<PhaseTime> phases_;
};

}  // namespace feedsim::bench
