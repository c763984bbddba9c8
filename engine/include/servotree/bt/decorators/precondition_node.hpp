// Precondition: evaluates the script `if` before starting the child; if it is false, returns
// `else` (FAILURE by default) without ticking the child. Once the child runs, the script is
// not evaluated again until the child finishes (or is halted).
//   <Precondition if="battery > 0.2" else="SKIPPED"> <Fly/> </Precondition>
#pragma once

#include <memory>
#include <optional>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class PortScript;

class PreconditionNode : public DecoratorNode {
 public:
  /// Parses a literal `if` script at once: a bad script fails the tree's creation.
  PreconditionNode(std::string name, NodeConfig config);
  ~PreconditionNode() override;

  static PortsList providedPorts() {
    return {InputPort<std::string>("if"),
            InputPort<NodeStatus>("else", NodeStatus::FAILURE, "Return status if condition is false")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::unique_ptr<PortScript> script_;
  std::optional<NodeStatus> else_literal_;
  bool child_running_ = false;
};

}  // namespace servotree::bt
