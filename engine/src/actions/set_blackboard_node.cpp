// SetBlackboard, as BehaviorTree.CPP v4's SetBlackboardNode.
#include "servotree/bt/actions/set_blackboard_node.hpp"

namespace servotree::bt {

NodeStatus SetBlackboardNode::tick() {
  const std::string output_key = getInputOrThrow<std::string>("output_key");
  const auto& ports = config().input_ports;
  auto value_port = ports.find("value");
  if (value_port == ports.end()) throw RuntimeError(describe() + ", port 'value': is missing");
  const std::string& value_text = value_port->second;
  Blackboard& blackboard = *config().blackboard;

  Any value;
  if (auto source_key = blackboardKeyOf(value_text, "value")) {
    auto source = blackboard.getEntry(*source_key);
    if (!source)
      throw RuntimeError(describe() + ", port 'value': blackboard entry '" + std::string(*source_key) + "' does not exist");
    // A copy keeps the source's type: the destination is created with it.
    if (!blackboard.getEntry(output_key)) blackboard.createEntry(output_key, source->info);
    std::lock_guard<std::mutex> lock(source->mutex);
    value = source->value;
  } else {
    value = Any(value_text);
  }
  // An entry that exists but was never written: nothing to copy.
  if (value.empty()) return NodeStatus::FAILURE;

  try {
    // A text written into a typed entry is converted to that type by the blackboard.
    blackboard.setAny(output_key, std::move(value));
  } catch (const std::exception& e) {
    throw LogicError(describe() + ": " + e.what());
  }
  return NodeStatus::SUCCESS;
}

}  // namespace servotree::bt
