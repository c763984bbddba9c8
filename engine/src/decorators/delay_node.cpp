// Delay, as BehaviorTree.CPP v4's DelayNode.
#include "servotree/bt/decorators/delay_node.hpp"

#include "port_cache.hpp"
#include "timer_queue.hpp"

namespace servotree::bt {

DelayNode::DelayNode(std::string name, NodeConfig config)
    : DecoratorNode(std::move(name), std::move(config)), timer_(std::make_unique<TimerQueue>()) {}

DelayNode::~DelayNode() = default;

NodeStatus DelayNode::tick() {
  const unsigned msec = readCachedInput<unsigned>(*this, "delay_msec", msec_literal_).value();

  if (!delay_started_) {
    delay_started_ = true;
    delay_complete_ = false;
    setStatus(NodeStatus::RUNNING);
    timer_id_ = timer_->add(std::chrono::milliseconds(msec), [this] {
      delay_complete_ = true;
      emitWakeUpSignal();
    });
  }

  if (!delay_complete_) return NodeStatus::RUNNING;

  // The delay is over: from now on the child decides. A skipped child leaves the delay
  // completed, so the next tick goes straight to the child (as in BehaviorTree.CPP).
  const NodeStatus child_status = child_->executeTick();
  if (isStatusCompleted(child_status)) {
    delay_started_ = false;
    resetChild();
  }
  return child_status;
}

void DelayNode::halt() {
  delay_started_ = false;
  timer_->cancelAll();
  DecoratorNode::halt();
}

}  // namespace servotree::bt
