#include "servotree/nodes/task_context.hpp"

#include "servotree/bt/errors.hpp"

namespace servotree::nodes {

robot::Robot& TaskContext::arm() const {
  if (!robot) throw bt::RuntimeError("task context: no robot (TaskContext::robot is null); give the context a robot before ticking task nodes");
  return *robot;
}

}  // namespace servotree::nodes
