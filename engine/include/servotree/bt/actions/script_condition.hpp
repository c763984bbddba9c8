// ScriptCondition: evaluates `code` (the script language); SUCCESS if it is true, else FAILURE.
//   <ScriptCondition code="battery > 0.2 && !docked"/>
#pragma once

#include <memory>

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class PortScript;

class ScriptCondition : public ConditionNode {
 public:
  /// Parses a literal `code` at once: a bad script fails the tree's creation.
  ScriptCondition(std::string name, NodeConfig config);
  ~ScriptCondition() override;

  static PortsList providedPorts() {
    return {InputPort("code", "Piece of code that can be parsed. Must return false or true")};
  }

 protected:
  NodeStatus tick() override;

 private:
  std::unique_ptr<PortScript> script_;
};

}  // namespace servotree::bt
