// The one small arm interface the feeding sequencer (Lua) drives: moves, the paper's motions,
// pause/resume, jogging and the arm's state. The simulator implements it with an ArmController
// (SimArm); a real arm could implement it too. Frames: world, z up; m, rad, s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "feedsim/controller.hpp"
#include "feedsim/error.hpp"
#include "feedsim/feeding_motions.hpp"

namespace feedsim {

// One straight leg of a move: the tool's tip to T_world_tip at `speed` (m/s).
struct MoveLeg {
  Eigen::Isometry3d T_world_tip = Eigen::Isometry3d::Identity();
  double speed = 0.10;
};

class ArmInterface {
 public:
  virtual ~ArmInterface() = default;
  // Straight-line moves of `tool`'s tip ("spoon" or "pusher") through `legs`, one after another.
  // Refused, before anything moves, when any leg is out of reach (controller.hpp, run()) or the
  // arm is busy: the legs are checked whole.
  virtual Status moveTo(const std::string& tool, const std::vector<MoveLeg>& legs) = 0;
  // The same checks as moveTo, from where the arm is, and nothing moves or is queued.
  virtual Status checkMove(const std::string& tool, const std::vector<MoveLeg>& legs) const = 0;
  // The scoop (approach, scoop, lift) and regroup arcs (each: approach, arc, lift), the arcs one
  // after another and checked whole before anything moves: feeding_motions.hpp.
  virtual Status scoop(const ScoopPlan& plan) = 0;
  virtual Status regroup(const std::vector<RegroupPlan>& arcs) = 0;
  // Decelerate within the acceleration limit and hold / go on along the same path.
  virtual void pause() = 0;
  virtual void resume() = 0;
  // Drop every queued motion and hold; `reason` is kept as the stop reason.
  virtual void stop(const std::string& reason) = 0;
  // Jog: a twist (m/s, rad/s) in the tool's or the world frame until the next call; zero = hold.
  virtual void jog(const Twist& twist, TwistFrame frame) = 0;
  virtual bool busy() const = 0;                // a motion is queued or running
  virtual bool paused() const = 0;
  virtual bool atRest() const = 0;              // nothing moves (idle, or paused and stopped)
  virtual std::string state() const = 0;        // running segment ("approach", "scoop", ...) or "hold"
  virtual Result<Eigen::Isometry3d> tipPose(const std::string& tool) const = 0;  // T_world_tip now
  // Why the last motion ended early (singularity, joint limit, tracking error, stop()), if it did.
  virtual std::optional<std::string> stopReason() const = 0;
  virtual Eigen::Vector3d basePosition() const = 0;  // the arm's base (root) in the world (m)
};

// The simulated arm: the interface on an ArmController.
class SimArm : public ArmInterface {
 private:
  Result<std::vector<motion::Motion>> legMotions(const std::string& tool, const std::vector<MoveLeg>& legs) const;

 public:
  explicit SimArm(ArmController& controller) : c_(controller) {}
  Status moveTo(const std::string& tool, const std::vector<MoveLeg>& legs) override;
  Status checkMove(const std::string& tool, const std::vector<MoveLeg>& legs) const override;
  Status scoop(const ScoopPlan& plan) override;
  Status regroup(const std::vector<RegroupPlan>& arcs) override;
  void pause() override { c_.pause(); }
  void resume() override { c_.resume(); }
  void stop(const std::string& reason) override { c_.stop(reason); }
  void jog(const Twist& twist, TwistFrame frame) override { c_.commandTwist(twist, frame); }
  bool busy() const override { return c_.busy(); }
  bool paused() const override { return c_.paused(); }
  bool atRest() const override { return c_.atRest(); }
  std::string state() const override { return c_.state(); }
  Result<Eigen::Isometry3d> tipPose(const std::string& tool) const override { return c_.toolTipPose(tool); }
  std::optional<std::string> stopReason() const override { return c_.stopReason(); }
  Eigen::Vector3d basePosition() const override { return c_.rootPose().translation(); }

 private:
  ArmController& c_;
};

}  // namespace feedsim
