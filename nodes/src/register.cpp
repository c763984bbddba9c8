#include "servotree/nodes/register.hpp"

#include "servotree/nodes/any_demo_matches.hpp"
#include "servotree/nodes/go_home.hpp"
#include "servotree/nodes/grasp.hpp"
#include "servotree/nodes/insert.hpp"
#include "servotree/nodes/is_holding.hpp"
#include "servotree/nodes/objects_on_table.hpp"
#include "servotree/nodes/recover.hpp"
#include "servotree/nodes/select_demo.hpp"
#include "servotree/nodes/servo_to_frame.hpp"

namespace servotree::nodes {

namespace {

// registerNodeType<T>(id, context), plus the node's description for `servotree nodes --xml`.
template <typename T>
void registerTaskNode(bt::BehaviorTreeFactory& factory, const std::string& id, const TaskContextPtr& context) {
  bt::TreeNodeManifest manifest;
  manifest.type = bt::detail::nodeTypeOf<T>();
  manifest.registration_id = id;
  manifest.ports = T::providedPorts();
  manifest.description = T::kDescription;
  factory.registerBuilder(std::move(manifest), [context](const std::string& name, bt::NodeConfig config) {
    return bt::TreeNode::Ptr(new T(name, std::move(config), context));
  });
}

}  // namespace

void registerTaskNodes(bt::BehaviorTreeFactory& factory, TaskContextPtr context) {
  if (!context) throw bt::RuntimeError("registerTaskNodes: the task context is null");
  registerTaskNode<SelectDemo>(factory, "SelectDemo", context);
  registerTaskNode<ServoToFrame>(factory, "ServoToFrame", context);
  registerTaskNode<Grasp>(factory, "Grasp", context);
  registerTaskNode<Insert>(factory, "Insert", context);
  registerTaskNode<IsHolding>(factory, "IsHolding", context);
  registerTaskNode<AnyDemoMatches>(factory, "AnyDemoMatches", context);
  registerTaskNode<GoHome>(factory, "GoHome", context);
  registerTaskNode<ObjectsOnTable>(factory, "ObjectsOnTable", context);
  registerRecover(factory, context);
}

}  // namespace servotree::nodes
