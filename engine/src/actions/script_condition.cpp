// ScriptCondition, as BehaviorTree.CPP v4's.
#include "servotree/bt/actions/script_condition.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

ScriptCondition::ScriptCondition(std::string name, NodeConfig config)
    : ConditionNode(std::move(name), std::move(config)), script_(std::make_unique<PortScript>("code")) {
  script_->loadIfLiteral(*this);
}

ScriptCondition::~ScriptCondition() = default;

NodeStatus ScriptCondition::tick() {
  const Any result = runNodeScript(*this, script_->load(*this));
  auto truth = result.tryCast<bool>();
  if (!truth) throw RuntimeError(describe() + ": the script must give true or false: " + truth.error());
  return *truth ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace servotree::bt
