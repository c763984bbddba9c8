// A robot::Robot that forwards every call to a real robot and times it on a ShareClock:
// observe() as rendering (the simulated camera renders there), advance() as physics, the
// commands as commands. Counts control periods and observations, so a benchmark can report
// per-step figures and how many frames were rendered. With a frame every step it also renders
// the camera in a control period where no node observed (GoHome, Insert's back-off), as a real
// camera streams frames nobody reads, so that every period costs one frame at least.
#pragma once

#include "servotree/robot/robot.hpp"
#include "share_clock.hpp"

namespace servotree::bench {

class TimedRobot : public robot::Robot {
 public:
  /// `inner` and `clock` must outlive this robot.
  TimedRobot(robot::Robot& inner, ShareClock& clock, bool frame_every_step)
      : inner_(inner), clock_(clock), frame_every_step_(frame_every_step) {}

  robot::Observation observe() override {
    ShareClock::Scope scope(clock_, ShareClock::kRendering);
    ++observations_;
    observed_this_step_ = true;
    return inner_.observe();
  }
  robot::CommandResult commandTcp(const robot::TcpTarget& target) override {
    ShareClock::Scope scope(clock_, ShareClock::kCommands);
    return inner_.commandTcp(target);
  }
  void commandGripper(robot::GripperCommand command) override {
    ShareClock::Scope scope(clock_, ShareClock::kCommands);
    inner_.commandGripper(command);
  }
  robot::MotionReport advance() override {
    if (frame_every_step_ && !observed_this_step_) (void)observe();
    observed_this_step_ = false;
    ShareClock::Scope scope(clock_, ShareClock::kPhysics);
    ++control_steps_;
    return inner_.advance();
  }
  void halt() override {
    ShareClock::Scope scope(clock_, ShareClock::kCommands);
    inner_.halt();
  }
  const robot::Workspace& workspace() const override { return inner_.workspace(); }
  double controlPeriod() const override { return inner_.controlPeriod(); }

  /// advance() calls so far.
  long controlSteps() const { return control_steps_; }
  /// Frames rendered so far (the nodes' observations and the streamed ones).
  long observations() const { return observations_; }

 private:
  robot::Robot& inner_;
  ShareClock& clock_;
  bool frame_every_step_;
  bool observed_this_step_ = false;
  long control_steps_ = 0;
  long observations_ = 0;
};

}  // namespace servotree::bench
