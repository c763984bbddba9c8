// Tree: an instantiated behaviour tree, owning its nodes and blackboards. Tick it with
// tickOnce() from a control loop, or run it to the end with tickWhileRunning().
// Thread-safety: tick and halt from one thread; nodes may wake the tree from any thread.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "servotree/bt/blackboard.hpp"
#include "servotree/bt/tree_context.hpp"
#include "servotree/bt/tree_node.hpp"

namespace servotree::bt {

/// Keeps an observer subscribed; unsubscribes when destroyed (safe after the tree is gone).
class ObserverHandle {
 public:
  ObserverHandle() = default;
  ObserverHandle(std::weak_ptr<TreeContext> context, std::uint64_t id) : context_(std::move(context)), id_(id) {}
  ObserverHandle(ObserverHandle&& other) noexcept { *this = std::move(other); }
  ObserverHandle& operator=(ObserverHandle&& other) noexcept;
  ~ObserverHandle() { reset(); }
  void reset();

 private:
  std::weak_ptr<TreeContext> context_;
  std::uint64_t id_ = 0;
};

class Tree {
 public:
  /// One instance of a <BehaviorTree>: the main tree, or one per <SubTree> element.
  struct Subtree {
    std::string tree_id;        ///< the <BehaviorTree ID>
    std::string instance_path;  ///< "" for the main tree, else the SubTree node's path
    Blackboard::Ptr blackboard;
    std::vector<TreeNode::Ptr> nodes;  ///< in depth-first order; nodes[0] is its root
  };

  Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();

  /// One tick of the root, whatever the nodes ask for.
  NodeStatus tickExactlyOnce();
  /// One tick, repeated at once while a node emitted a wake-up (a synchronous loop iteration
  /// of Repeat, RetryUntilSuccessful, SequenceWithMemory, or a timer that fired).
  NodeStatus tickOnce();
  /// Ticks until the root is no longer RUNNING, sleeping up to `period` between ticks (a
  /// wake-up ends the sleep early). `max_ticks` > 0 stops after that many ticks (then RUNNING).
  NodeStatus tickWhileRunning(std::chrono::milliseconds period = std::chrono::milliseconds(10),
                              long max_ticks = 0);
  /// Halts every running node; the tree is IDLE afterwards.
  void haltTree();
  /// Waits up to `timeout`; returns early (true) if a node emitted a wake-up.
  bool sleep(std::chrono::nanoseconds timeout);

  TreeNode* rootNode() const;
  Blackboard::Ptr rootBlackboard() const;
  const std::vector<Subtree>& subtrees() const { return subtrees_; }
  /// Calls `visitor` on every node, main tree first, depth-first.
  void applyVisitor(const std::function<void(const TreeNode&)>& visitor) const;
  std::size_t nodeCount() const;
  /// The file the main tree came from ("<string>" for text).
  const std::string& sourceFile() const { return source_file_; }

  /// Observe every status change of every node. Keep the handle as long as you listen.
  [[nodiscard]] ObserverHandle subscribeToStatusChanges(StatusChangeCallback callback);
  /// Observe every tick of every node with its duration (costs two clock reads per tick).
  [[nodiscard]] ObserverHandle subscribeToTicks(TickCallback callback);

  // Used by the factory while building the tree.
  TreeContext* context() const { return context_.get(); }
  /// Adds a subtree instance; returns its index for subtreeAt().
  std::size_t addSubtree(Subtree subtree);
  Subtree& subtreeAt(std::size_t index) { return subtrees_.at(index); }
  void setSourceFile(std::string file) { source_file_ = std::move(file); }

 private:
  NodeStatus tickRoot(bool repeat_on_wake_up);

  std::shared_ptr<TreeContext> context_;
  std::vector<Subtree> subtrees_;
  std::string source_file_;
};

}  // namespace servotree::bt
