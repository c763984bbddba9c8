// Sleep, as BehaviorTree.CPP v4's SleepNode.
#include "servotree/bt/actions/sleep_node.hpp"

#include "port_cache.hpp"
#include "timer_queue.hpp"

namespace servotree::bt {

SleepNode::SleepNode(std::string name, NodeConfig config)
    : StatefulActionNode(std::move(name), std::move(config)), timer_(std::make_unique<TimerQueue>()) {}

SleepNode::~SleepNode() = default;

NodeStatus SleepNode::onStart() {
  const unsigned msec = readCachedInput<unsigned>(*this, "msec", msec_literal_).value();
  if (msec == 0) return NodeStatus::SUCCESS;
  timer_waiting_ = true;
  timer_id_ = timer_->add(std::chrono::milliseconds(msec), [this] {
    // Cleared before the wake-up, so that the tick it causes sees the sleep as over.
    timer_waiting_ = false;
    emitWakeUpSignal();
  });
  return NodeStatus::RUNNING;
}

NodeStatus SleepNode::onRunning() { return timer_waiting_ ? NodeStatus::RUNNING : NodeStatus::SUCCESS; }

void SleepNode::onHalted() {
  timer_->cancel(timer_id_);
  timer_waiting_ = false;
}

}  // namespace servotree::bt
