// registerBuiltinNodes: every node type the engine provides, under BehaviorTree.CPP v4's IDs,
// so that trees written for BehaviorTree.CPP find the same nodes. (SubTree is registered by
// the factory itself.)
#include "servotree/bt/actions/always_failure_node.hpp"
#include "servotree/bt/actions/always_success_node.hpp"
#include "servotree/bt/actions/script_condition.hpp"
#include "servotree/bt/actions/script_node.hpp"
#include "servotree/bt/actions/set_blackboard_node.hpp"
#include "servotree/bt/actions/sleep_node.hpp"
#include "servotree/bt/actions/unset_blackboard_node.hpp"
#include "servotree/bt/actions/was_entry_updated_node.hpp"
#include "servotree/bt/controls/fallback_node.hpp"
#include "servotree/bt/controls/if_then_else_node.hpp"
#include "servotree/bt/controls/parallel_all_node.hpp"
#include "servotree/bt/controls/parallel_node.hpp"
#include "servotree/bt/controls/reactive_fallback.hpp"
#include "servotree/bt/controls/reactive_sequence.hpp"
#include "servotree/bt/controls/sequence_node.hpp"
#include "servotree/bt/controls/sequence_with_memory_node.hpp"
#include "servotree/bt/controls/switch_node.hpp"
#include "servotree/bt/controls/try_catch_node.hpp"
#include "servotree/bt/controls/while_do_else_node.hpp"
#include "servotree/bt/decorators/delay_node.hpp"
#include "servotree/bt/decorators/force_failure_node.hpp"
#include "servotree/bt/decorators/force_success_node.hpp"
#include "servotree/bt/decorators/inverter_node.hpp"
#include "servotree/bt/decorators/keep_running_until_failure_node.hpp"
#include "servotree/bt/decorators/loop_node.hpp"
#include "servotree/bt/decorators/precondition_node.hpp"
#include "servotree/bt/decorators/repeat_node.hpp"
#include "servotree/bt/decorators/retry_node.hpp"
#include "servotree/bt/decorators/run_once_node.hpp"
#include "servotree/bt/decorators/skip_unless_updated_node.hpp"
#include "servotree/bt/decorators/timeout_node.hpp"
#include "servotree/bt/factory.hpp"

namespace servotree::bt {

void registerBuiltinNodes(BehaviorTreeFactory& factory) {
  factory.registerNodeType<SequenceNode>("Sequence");
  factory.registerNodeType<SequenceNode>("AsyncSequence", true);
  factory.registerNodeType<SequenceWithMemory>("SequenceWithMemory");
  factory.registerNodeType<ReactiveSequence>("ReactiveSequence");
  factory.registerNodeType<FallbackNode>("Fallback");
  factory.registerNodeType<FallbackNode>("AsyncFallback", true);
  factory.registerNodeType<ReactiveFallback>("ReactiveFallback");
  factory.registerNodeType<ParallelNode>("Parallel");
  factory.registerNodeType<ParallelAllNode>("ParallelAll");
  factory.registerNodeType<IfThenElseNode>("IfThenElse");
  factory.registerNodeType<WhileDoElseNode>("WhileDoElse");
  factory.registerNodeType<SwitchNode<2>>("Switch2");
  factory.registerNodeType<SwitchNode<3>>("Switch3");
  factory.registerNodeType<SwitchNode<4>>("Switch4");
  factory.registerNodeType<SwitchNode<5>>("Switch5");
  factory.registerNodeType<SwitchNode<6>>("Switch6");
  factory.registerNodeType<TryCatchNode>("TryCatch");

  factory.registerNodeType<InverterNode>("Inverter");
  factory.registerNodeType<ForceSuccessNode>("ForceSuccess");
  factory.registerNodeType<ForceFailureNode>("ForceFailure");
  factory.registerNodeType<RepeatNode>("Repeat");
  factory.registerNodeType<RetryNode>("RetryUntilSuccessful");
  factory.registerNodeType<KeepRunningUntilFailureNode>("KeepRunningUntilFailure");
  factory.registerNodeType<TimeoutNode>("Timeout");
  factory.registerNodeType<DelayNode>("Delay");
  factory.registerNodeType<RunOnceNode>("RunOnce");
  factory.registerNodeType<PreconditionNode>("Precondition");
  factory.registerNodeType<EntryUpdatedDecorator>("SkipUnlessUpdated", NodeStatus::SKIPPED);
  factory.registerNodeType<EntryUpdatedDecorator>("WaitValueUpdate", NodeStatus::RUNNING);
  factory.registerNodeType<LoopNode<int>>("LoopInt");
  factory.registerNodeType<LoopNode<double>>("LoopDouble");
  factory.registerNodeType<LoopNode<std::string>>("LoopString");
  factory.registerNodeType<LoopNode<bool>>("LoopBool");

  factory.registerNodeType<AlwaysSuccessNode>("AlwaysSuccess");
  factory.registerNodeType<AlwaysFailureNode>("AlwaysFailure");
  factory.registerNodeType<SleepNode>("Sleep");
  factory.registerNodeType<SetBlackboardNode>("SetBlackboard");
  factory.registerNodeType<UnsetBlackboardNode>("UnsetBlackboard");
  factory.registerNodeType<ScriptNode>("Script");
  factory.registerNodeType<ScriptCondition>("ScriptCondition");
  factory.registerNodeType<EntryUpdatedAction>("WasEntryUpdated");
}

}  // namespace servotree::bt
