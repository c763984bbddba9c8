// Names of statuses and node kinds, as BehaviorTree.CPP and Groot2 spell them.
#include "servotree/bt/status.hpp"

namespace servotree::bt {

std::string_view toString(NodeStatus status) {
  switch (status) {
    case NodeStatus::IDLE: return "IDLE";
    case NodeStatus::RUNNING: return "RUNNING";
    case NodeStatus::SUCCESS: return "SUCCESS";
    case NodeStatus::FAILURE: return "FAILURE";
    case NodeStatus::SKIPPED: return "SKIPPED";
  }
  return "UNKNOWN";
}

std::string_view toString(NodeType type) {
  switch (type) {
    case NodeType::Action: return "Action";
    case NodeType::Condition: return "Condition";
    case NodeType::Control: return "Control";
    case NodeType::Decorator: return "Decorator";
    case NodeType::SubTree: return "SubTree";
    case NodeType::Undefined: break;
  }
  return "Undefined";
}

std::ostream& operator<<(std::ostream& out, NodeStatus status) { return out << toString(status); }
std::ostream& operator<<(std::ostream& out, NodeType type) { return out << toString(type); }

}  // namespace servotree::bt
