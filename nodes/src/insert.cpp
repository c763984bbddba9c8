#include "servotree/nodes/insert.hpp"

#include <stdexcept>

namespace servotree::nodes {

// The driver observes once per tick; keeping that observation lets the node watch the gripper
// width during the carry without rendering a second image per tick.
class Insert::WatchedRobot : public robot::Robot {
 public:
  explicit WatchedRobot(robot::Robot& inner) : inner_(&inner) {}
  robot::Observation observe() override {
    last_ = inner_->observe();
    observed_ = true;
    return last_;
  }
  robot::CommandResult commandTcp(const robot::TcpTarget& target) override { return inner_->commandTcp(target); }
  void commandGripper(robot::GripperCommand command) override { inner_->commandGripper(command); }
  robot::MotionReport advance() override { return inner_->advance(); }
  void halt() override { inner_->halt(); }
  const robot::Workspace& workspace() const override { return inner_->workspace(); }
  double controlPeriod() const override { return inner_->controlPeriod(); }

  /// The observation the last tick started from, if it observed.
  const robot::Observation* last() const { return observed_ ? &last_ : nullptr; }

 private:
  robot::Robot* inner_;
  robot::Observation last_;
  bool observed_ = false;
};

Insert::Insert(const std::string& name, bt::NodeConfig config, TaskContextPtr context)
    : TaskNode(name, std::move(config), std::move(context)) {}
Insert::~Insert() = default;

bt::PortsList Insert::providedPorts() {
  return {bt::InputPort<std::string>("demo", "name of the demonstration whose insert part to replay"),
          bt::InputPort<double>("back_off_m", 0.08,
                                "how far the TCP backs off straight up after the release when the demo has no "
                                "retreat part"),
          bt::OutputPort<int>("servo_steps", "{servo_steps}", "control steps taken so far (all phases)"),
          reasonPort()};
}

void Insert::startPart(const std::string& part) {
  TaskContext* ctx = &context();
  const std::size_t index = index_;
  servo::KeyframeSource frames = [ctx, index](std::size_t frame) { return ctx->pool.target(index, frame); };
  driver_.reset();
  try {
    tracker_ = std::make_unique<servo::SequenceTracker>(ctx->pool[index].demo, part, flow(), ctx->sequence, frames);
  } catch (const std::invalid_argument& e) {
    invalid(e.what());
  }
  driver_ = std::make_unique<TrackerDriver>(*watched_, *tracker_);
  phase_ticks_ = 0;
}

bt::NodeStatus Insert::onStart() {
  demo_ = input<std::string>("demo");
  back_off_m_ = input<double>("back_off_m");
  if (!(back_off_m_ >= 0.0 && back_off_m_ < 1.0)) invalid("back_off_m must be in [0, 1) m, got " + std::to_string(back_off_m_));
  index_ = demoIndex(demo_);
  requirePart(index_, "insert");
  has_retreat_ = context().pool.partStart(index_, "retreat").has_value();
  watched_ = std::make_unique<WatchedRobot>(arm());
  phase_ = Phase::Insert;
  released_ = false;
  total_ticks_ = 0;
  startPart("insert");
  return onRunning();
}

bt::NodeStatus Insert::onRunning() {
  const bt::NodeStatus status = phase_ == Phase::BackOff ? stepBackOff() : stepPart();
  output("servo_steps", total_ticks_);
  return status;
}

bt::NodeStatus Insert::stepPart() {
  const std::string part = phase_ == Phase::Insert ? "insert" : "retreat";
  const std::string what = "part '" + part + "' of " + demo_;
  DriverTick tick;
  try {
    tick = driver_->tick();
  } catch (const servo::DemoFormatError& e) {
    driver_->halt();
    invalid(e.what());
  }
  ++phase_ticks_;
  ++total_ticks_;
  if (phase_ == Phase::Insert && !released_) {
    // The width was read before this tick's command, so the release itself is never mistaken
    // for a drop; a block that left the fingers shows as a width outside the held range.
    if (const robot::Observation* seen = watched_->last(); seen && !context().holding(seen->gripper_width_m)) {
      driver_->halt();
      const std::string width = formatShort(seen->gripper_width_m * 1000.0) + " mm";
      return fail(total_ticks_ == 1 ? "nothing held at the start of the insert (width " + width + ")"
                                    : "dropped while carrying (width " + width + ")");
    }
    if (tick.action.kind == servo::TrackerActionKind::SetGripper && tick.action.gripper == servo::GripperCommand::kOpen)
      released_ = true;
  }
  if (tick.failed()) return fail(what + ": " + tick.error);
  if (tick.done()) {
    if (phase_ == Phase::Insert && !released_) return fail(what + ": the part ended without opening the gripper");
    if (phase_ == Phase::Insert && has_retreat_) {
      phase_ = Phase::Retreat;
      startPart("retreat");
      return bt::NodeStatus::RUNNING;
    }
    if (phase_ == Phase::Insert) {
      phase_ = Phase::BackOff;
      phase_ticks_ = 0;
      driver_.reset();
      tracker_.reset();
      Eigen::Isometry3d goal = arm().observe().T_base_tcp;
      goal.translation().z() += back_off_m_;
      const robot::CommandResult c = arm().commandTcp(robot::TcpTarget::fullPose(goal));
      if (!c) return fail("back-off goal " + formatShort(back_off_m_ * 100.0) + " cm up refused: " + c.error);
      return bt::NodeStatus::RUNNING;
    }
    return finish();
  }
  if (phase_ticks_ >= context().max_ticks_per_node) {
    driver_->halt();
    return fail(what + ": timeout after " + std::to_string(phase_ticks_) + " control steps");
  }
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus Insert::stepBackOff() {
  const robot::MotionReport report = arm().advance();
  ++phase_ticks_;
  ++total_ticks_;
  switch (report.state) {
    case robot::MotionState::kReached: return finish();
    case robot::MotionState::kBlocked:
    case robot::MotionState::kFault:
      arm().halt();
      return fail(std::string("backing off after the release: robot ") + robot::toString(report.state) + ": " +
                  report.message);
    case robot::MotionState::kIdle:
      return fail("backing off after the release: the robot dropped the motion (idle)");
    case robot::MotionState::kMoving: break;
  }
  if (phase_ticks_ >= context().max_ticks_per_node) {
    arm().halt();
    return fail("backing off after the release: timeout after " + std::to_string(phase_ticks_) + " control steps");
  }
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus Insert::finish() {
  const std::string how = has_retreat_ ? "replayed its retreat" : "backed off " + formatShort(back_off_m_ * 100.0) + " cm";
  emitStep("insert", "released the block with " + demo_ + " and " + how + " (" + std::to_string(total_ticks_) + " steps)",
           JsonObject().add("demo", demo_).add("retreat", has_retreat_ ? "demo" : "straight_up").add("steps", total_ticks_));
  driver_.reset();
  tracker_.reset();
  return bt::NodeStatus::SUCCESS;
}

void Insert::onHalted() {
  if (driver_) driver_->halt();
  else arm().halt();
}

}  // namespace servotree::nodes
