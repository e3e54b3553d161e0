// Ids of a PhysicsWorld's robots and bodies (physics.hpp): typed, so that a body id is not a
// robot id and neither is an int, and stamped with the world that made them, so that an id used
// with another world, or one that was never made, is refused instead of read out of range.
#pragma once

#include <cstdint>
#include <stdexcept>

namespace feedsim {

class PhysicsWorld;

// An id used with a world that did not make it, or a default (invalid) id: a programming error,
// never bad input (no id is read from a file). Thrown by PhysicsWorld with what it is:
// "PhysicsWorld::bodyPose: body 12 is of another world".
struct StaleIdError : std::out_of_range {
  using std::out_of_range::out_of_range;
};

template <typename Tag>
class WorldId {
 public:
  constexpr WorldId() = default;                       // no object: valid() is false
  constexpr int index() const { return index_; }       // 0, 1, ... in the order its world added them
  constexpr bool valid() const { return index_ >= 0; }
  constexpr std::uint32_t world() const { return world_; }  // the stamp of the world that made it (0: none)
  friend constexpr bool operator==(WorldId a, WorldId b) { return a.index_ == b.index_ && a.world_ == b.world_; }
  friend constexpr bool operator!=(WorldId a, WorldId b) { return !(a == b); }
  friend constexpr bool operator<(WorldId a, WorldId b) {  // for ordered containers
    return a.world_ != b.world_ ? a.world_ < b.world_ : a.index_ < b.index_;
  }

 private:
  friend class PhysicsWorld;
  constexpr WorldId(int index, std::uint32_t world) : index_(index), world_(world) {}
  int index_ = -1;
  std::uint32_t world_ = 0;
};

// Writes the id's index (test messages, logs); `Stream` is any std::ostream.
template <typename Stream, typename Tag>
Stream& operator<<(Stream& out, WorldId<Tag> id) {
  out << id.index();
  return out;
}

using BodyId = WorldId<struct BodyTag>;    // a static or dynamic body (addStatic*, addDynamicSphere)
using RobotId = WorldId<struct RobotTag>;  // an articulation (addRobot)

}  // namespace feedsim
