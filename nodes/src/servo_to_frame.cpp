#include "servotree/nodes/servo_to_frame.hpp"

#include <stdexcept>

namespace servotree::nodes {

bt::PortsList ServoToFrame::providedPorts() {
  return {bt::InputPort<std::string>("demo", "name of the demonstration to replay (e.g. {demo} from SelectDemo)"),
          bt::InputPort<std::string>("part", "grasp", "the demonstration's part to replay: grasp, insert, retreat, ..."),
          bt::OutputPort<int>("servo_steps", "{servo_steps}", "control steps taken so far"),
          reasonPort()};
}

bt::NodeStatus ServoToFrame::onStart() {
  driver_.reset();
  tracker_.reset();
  demo_ = input<std::string>("demo");
  part_ = input<std::string>("part");
  const std::size_t index = demoIndex(demo_);
  requirePart(index, part_);
  TaskContext* ctx = &context();
  // The pool entry holds the manifest only; servo targets are read from the demo folder when
  // the tracker reaches them.
  servo::KeyframeSource frames = [ctx, index](std::size_t frame) { return ctx->pool.target(index, frame); };
  // The object the selection found this demo's object on: the servo keeps to it.
  servo::SequenceParams params = ctx->sequence;
  if (ctx->selected_object && ctx->selected_object->demo == demo_ && ctx->selected_object->part == part_)
    params.servo.target_object = ctx->selected_object->footprint;
  try {
    tracker_ = std::make_unique<servo::SequenceTracker>(ctx->pool[index].demo, part_, flow(), params, frames);
  } catch (const std::invalid_argument& e) {
    invalid(e.what());
  }
  driver_ = std::make_unique<TrackerDriver>(arm(), *tracker_);
  return onRunning();
}

bt::NodeStatus ServoToFrame::onRunning() {
  DriverTick tick;
  try {
    tick = driver_->tick();
  } catch (const servo::DemoFormatError& e) {
    driver_->halt();
    invalid(e.what());
  }
  output("servo_steps", driver_->ticks());
  const std::string what = "part '" + part_ + "' of " + demo_;
  if (tick.done()) {
    emitStep("servo", "replayed " + what + " in " + std::to_string(driver_->ticks()) + " steps",
             JsonObject().add("demo", demo_).add("part", part_).add("steps", driver_->ticks()));
    return bt::NodeStatus::SUCCESS;
  }
  if (tick.failed()) return fail(what + ": " + tick.error);
  if (driver_->ticks() >= context().max_ticks_per_node) {
    driver_->halt();
    return fail(what + ": timeout after " + std::to_string(driver_->ticks()) + " control steps (plan item " +
                std::to_string(tracker_->currentItem()) + " of " + std::to_string(tracker_->plan().size()) + ")");
  }
  return bt::NodeStatus::RUNNING;
}

void ServoToFrame::onHalted() {
  if (driver_) driver_->halt();
}

}  // namespace servotree::nodes
