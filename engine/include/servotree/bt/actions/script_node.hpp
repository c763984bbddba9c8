// Script: runs a piece of the script language (`code`) on the blackboard; always SUCCESS.
//   <Script code="counter := 0; message := 'ready'"/>
// The language: docs/scripting.md.
#pragma once

#include <memory>

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class PortScript;

class ScriptNode : public SyncActionNode {
 public:
  /// Parses a literal `code` at once: a bad script fails the tree's creation.
  ScriptNode(std::string name, NodeConfig config);
  ~ScriptNode() override;

  static PortsList providedPorts() { return {InputPort<std::string>("code", "Piece of code that can be parsed")}; }

 protected:
  NodeStatus tick() override;

 private:
  std::unique_ptr<PortScript> script_;
};

}  // namespace servotree::bt
