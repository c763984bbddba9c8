// Timeout, as BehaviorTree.CPP v4's TimeoutNode, except that the timer thread only flags the
// timeout and wakes the tree; the child is halted by the tree's own thread, so that no node is
// ever touched by two threads at once.
#include "servotree/bt/decorators/timeout_node.hpp"

#include "port_cache.hpp"
#include "timer_queue.hpp"

namespace servotree::bt {

TimeoutNode::TimeoutNode(std::string name, NodeConfig config)
    : DecoratorNode(std::move(name), std::move(config)), timer_(std::make_unique<TimerQueue>()) {}

TimeoutNode::~TimeoutNode() = default;

NodeStatus TimeoutNode::tick() {
  const unsigned msec = readCachedInput<unsigned>(*this, "msec", msec_literal_).value();

  if (!timeout_started_) {
    timeout_started_ = true;
    timed_out_ = false;
    setStatus(NodeStatus::RUNNING);
    // msec="0" means no timeout, as in BehaviorTree.CPP.
    if (msec > 0) {
      timer_id_ = timer_->add(std::chrono::milliseconds(msec), [this] {
        timed_out_ = true;
        emitWakeUpSignal();
      });
    }
  }

  // Time is up while the child is still running: stop it and fail. (A child that is not
  // running, e.g. one that was skipped, is simply ticked, as BehaviorTree.CPP does.)
  if (timed_out_.exchange(false) && child_->status() == NodeStatus::RUNNING) {
    resetChild();
    timeout_started_ = false;
    return NodeStatus::FAILURE;
  }

  const NodeStatus child_status = child_->executeTick();
  if (isStatusCompleted(child_status)) {
    timeout_started_ = false;
    timer_->cancel(timer_id_);
    resetChild();
  }
  return child_status;
}

void TimeoutNode::halt() {
  timeout_started_ = false;
  timer_->cancelAll();
  DecoratorNode::halt();
}

}  // namespace servotree::bt
