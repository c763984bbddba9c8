// Groot2Publisher: lets Groot2 (the BehaviorTree.CPP editor) watch a running tree live: the
// tree, each node's status as it changes, and the blackboards on request. It speaks the
// protocol of BehaviorTree.CPP's Groot2 publisher: ZeroMQ request/reply on `port` and
// publish on `port + 1` (1667 and 1668 by default). Requests are answered on a thread of
// its own; the ticking thread only stores each status change in an array (no lock, no
// clock), so a publisher nobody connects to costs the tree nothing measurable, and a client
// that connects, leaves or sends garbage never stalls it. What is answered: docs/groot2.md.
//   Tree tree = factory.createTree("Main");
//   Groot2Publisher publisher(tree);   // create after the tree, destroy before it
//   tree.tickWhileRunning();
#pragma once

#include <memory>

#include "servotree/bt/tree.hpp"

namespace servotree::bt {

class Groot2Publisher {
 public:
  static constexpr unsigned kDefaultPort = 1667;

  /// Starts serving `tree`, which must outlive the publisher; create and destroy it while the
  /// tree is not being ticked. Throws RuntimeError if `port` or `port + 1` cannot be bound, or
  /// if this build of servotree has no ZeroMQ.
  explicit Groot2Publisher(Tree& tree, unsigned port = kDefaultPort);
  ~Groot2Publisher();
  Groot2Publisher(const Groot2Publisher&) = delete;
  Groot2Publisher& operator=(const Groot2Publisher&) = delete;

  /// The request/reply port (the publish port is the next one).
  unsigned port() const;
  /// How many requests have been answered (replies and error replies), for tests and logs.
  std::uint64_t requestsServed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace servotree::bt
