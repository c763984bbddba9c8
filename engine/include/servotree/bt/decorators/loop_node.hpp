// LoopInt, LoopDouble, LoopString, LoopBool: LoopNode<T> pops one value at a time from the
// front of a queue, writes it to `value` and ticks its child with it, as BehaviorTree.CPP
// v4's LoopNode. The queue is a "{key}" whose entry holds a SharedQueue<T> (popped in place,
// so other nodes see it shrink) or text, or a literal list "1;2;3" (copied afresh each time
// the loop starts). Each child SUCCESS gives RUNNING (the next value on the next tick), a
// child FAILURE gives FAILURE, and an empty queue gives `if_empty` (default SUCCESS).
// Loops over other types: factory.registerNodeType<LoopNode<MyType>>("LoopMyType") with a
// convertFromString<MyType> for literal lists.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

/// A queue a loop pops from; shared, so that popping changes the blackboard's queue in place.
template <typename T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

/// The queue a "a;b;c" list gives: each piece trimmed and converted to T.
template <typename T>
SharedQueue<T> queueFromString(std::string_view text) {
  auto queue = std::make_shared<std::deque<T>>();
  for (std::string_view piece : splitString(text, ';')) queue->push_back(convertFromString<T>(piece));
  return queue;
}

template <> inline SharedQueue<int> convertFromString<SharedQueue<int>>(std::string_view text) {
  return queueFromString<int>(text);
}
template <> inline SharedQueue<double> convertFromString<SharedQueue<double>>(std::string_view text) {
  return queueFromString<double>(text);
}
template <> inline SharedQueue<bool> convertFromString<SharedQueue<bool>>(std::string_view text) {
  return queueFromString<bool>(text);
}
template <> inline SharedQueue<std::string> convertFromString<SharedQueue<std::string>>(std::string_view text) {
  return queueFromString<std::string>(text);
}

template <typename T>
class LoopNode : public DecoratorNode {
 public:
  LoopNode(std::string name, NodeConfig config) : DecoratorNode(std::move(name), std::move(config)) {
    // A literal list is converted once; each run of the loop pops from a copy of it.
    const auto& ports = this->config().input_ports;
    if (auto it = ports.find("queue"); it != ports.end() && !blackboardKeyOf(it->second, "queue")) {
      try {
        literal_queue_ = convertFromString<SharedQueue<T>>(it->second);
      } catch (const std::exception& e) {
        throw RuntimeError(describe() + ", port 'queue': " + e.what());
      }
    }
  }

  static PortsList providedPorts() {
    // InOut: the queue an entry holds is changed in place.
    return {BidirectionalPort<SharedQueue<T>>("queue", "the values, as a {key} or a list such as 1;2;3"),
            InputPort<NodeStatus>("if_empty", NodeStatus::SUCCESS,
                                  "Status to return if queue is empty: SUCCESS, FAILURE, SKIPPED"),
            OutputPort<T>("value", "the value popped for this run of the child")};
  }

 protected:
  NodeStatus tick() override {
    const bool starting = status() == NodeStatus::IDLE;
    if (starting) {
      child_running_ = false;
      if (literal_queue_) queue_ = std::make_shared<std::deque<T>>(*literal_queue_);
    }
    bool popped = false;
    if (!child_running_) {
      if (!literal_queue_) readQueue(starting);
      if (queue_ && !queue_->empty()) {
        T value = std::move(queue_->front());
        queue_->pop_front();
        popped = true;
        if (auto written = setOutput("value", value); !written) throw RuntimeError(written.error());
      }
    }
    if (!popped && !child_running_) return getInputOrThrow<NodeStatus>("if_empty");

    if (starting) setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child_->executeTick();
    child_running_ = child_status == NodeStatus::RUNNING;
    if (isStatusCompleted(child_status)) resetChild();
    if (child_status == NodeStatus::FAILURE) return NodeStatus::FAILURE;
    // The next value is for the next tick; ask for it at once, as Repeat does between cycles.
    if (!child_running_ && requiresWakeUp() && queue_ && !queue_->empty()) emitWakeUpSignal();
    return NodeStatus::RUNNING;
  }

  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  /// Takes the queue from the port's entry: the entry's own queue (popped in place), or, when
  /// the entry holds text, a queue converted from it once per run (converting on every pop
  /// would start the list again each time and never end).
  void readQueue(bool starting) {
    auto key = blackboardKeyOf(config().input_ports.at("queue"), "queue");
    auto entry = key ? config().blackboard->getEntry(*key) : nullptr;
    if (!entry) throw RuntimeError(describe() + ", port 'queue': blackboard entry '" +
                                   std::string(key ? *key : "") + "' does not exist");
    std::lock_guard<std::mutex> lock(entry->mutex);
    if (const auto* shared = entry->value.template castPtr<SharedQueue<T>>()) {
      queue_ = *shared;
    } else if (entry->value.isString()) {
      if (starting) queue_ = convertFromString<SharedQueue<T>>(entry->value.stringValue());
    } else if (entry->value.empty()) {
      queue_.reset();
    } else {
      throw RuntimeError(describe() + ", port 'queue': blackboard entry '" + std::string(*key) + "' holds a " +
                         entry->value.typeName() + ", not a queue of " + demangle(typeid(T)));
    }
  }

  bool child_running_ = false;
  SharedQueue<T> literal_queue_;
  SharedQueue<T> queue_;
};

}  // namespace servotree::bt
