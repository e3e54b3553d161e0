// The overlay lines drawn over the scene (not hidden by it): the recorded points (mouth, plate
// centre, the fitted plate circle), the planned trajectory (the queued motions' paths, bright,
// and the last few already run, dim: approach, scoop curve, lift, regroup arc...), and,
// optionally, contact points with force arrows (1 cm per N, at most 20 cm). World frame, m.
#pragma once

#include <memory>
#include <vector>

#include "feedsim/motion.hpp"
#include "feedsim/session.hpp"
#include "viewer/gl/mesh.hpp"

namespace feedsim::viewer::gl {

class Overlay {
 public:
  // Adds the overlay of `session` now to `lines`.
  void build(const Session& session, bool contacts, Lines& lines);

 private:
  struct Seen {
    std::shared_ptr<const motion::Path> path;
    std::string state;
  };
  std::vector<Seen> recent_;  // paths seen queued, newest last (at most 8)
};

// The colour of a motion's path by its state name (scoop green, regroup cyan, the rest amber).
Eigen::Vector3f pathColour(const std::string& state);

}  // namespace feedsim::viewer::gl
