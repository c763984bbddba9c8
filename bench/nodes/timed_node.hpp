// A task node whose ticks are timed on a ShareClock: the real node (SelectDemo, ObjectsOnTable)
// registered under its own name, so a shipped tree runs unchanged and its selection time is
// measured where it happens.
#pragma once

#include <string>

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/task_context.hpp"
#include "share_clock.hpp"

namespace servotree::bench {

/// `Node` is a synchronous task node (its work is in tick()).
template <typename Node>
class TimedNode : public Node {
 public:
  TimedNode(const std::string& name, bt::NodeConfig config, nodes::TaskContextPtr context, ShareClock* clock,
            ShareClock::Share share)
      : Node(name, std::move(config), std::move(context)), clock_(clock), share_(share) {}

 protected:
  bt::NodeStatus tick() override {
    ShareClock::Scope scope(*clock_, share_);
    return Node::tick();
  }

 private:
  ShareClock* clock_;
  ShareClock::Share share_;
};

/// Replaces the registration `id` (done by nodes::registerTaskNodes) with the timed `Node`.
template <typename Node>
void registerTimed(bt::BehaviorTreeFactory& factory, const std::string& id, const nodes::TaskContextPtr& context,
                   ShareClock& clock, ShareClock::Share share) {
  factory.unregisterBuilder(id);
  factory.registerNodeType<TimedNode<Node>>(id, context, &clock, share);
}

}  // namespace servotree::bench
