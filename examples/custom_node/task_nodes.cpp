// An example task-node plugin: its node reads the robot through the TaskContext the host
// registered the task nodes with (typed, no global state). Load it with
// servotree::nodes::loadTaskPlugin(factory, "libtask_nodes.so", context); gripper.xml uses it.
#include <servotree/nodes/task_plugin.hpp>

namespace {

using namespace servotree;

/// SUCCESS when the fingers are open wider than `min_mm`; writes the measured width.
class GripperWiderThan : public bt::ConditionNode {
 public:
  // Task nodes take the context as a third constructor argument; the registration passes it.
  GripperWiderThan(const std::string& name, bt::NodeConfig config, nodes::TaskContextPtr context)
      : bt::ConditionNode(name, std::move(config)), context_(std::move(context)) {}

  static bt::PortsList providedPorts() {
    return {bt::InputPort<double>("min_mm", 10.0, "the opening the fingers must exceed, in millimetres"),
            bt::OutputPort<double>("width_mm", "{width_mm}", "the measured finger opening, in millimetres")};
  }

 protected:
  bt::NodeStatus tick() override {
    // arm() throws a clear error when the host gave the context no robot.
    const double width_mm = context_->arm().observe().gripper_width_m * 1000.0;
    if (auto written = setOutput("width_mm", width_mm); !written) throw bt::RuntimeError(written.error());
    return width_mm > getInputOrThrow<double>("min_mm") ? bt::NodeStatus::SUCCESS : bt::NodeStatus::FAILURE;
  }

 private:
  nodes::TaskContextPtr context_;
};

}  // namespace

SERVOTREE_REGISTER_TASK_NODES(factory, context) {
  factory.registerNodeType<GripperWiderThan>("GripperWiderThan", context);
}
