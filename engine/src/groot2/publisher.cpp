// Groot2Publisher over ZeroMQ (see groot2_publisher.hpp and docs/groot2.md). The tree thread
// writes status changes into the tree's status mirror; this file's server thread answers
// Groot2's requests from it.
#include "servotree/bt/loggers/groot2_publisher.hpp"

#include <atomic>
#include <map>
#include <random>
#include <thread>
#include <vector>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "groot2/msgpack.hpp"
#include "groot2/protocol.hpp"
#include "groot2/tree_xml.hpp"
#include "servotree/bt/errors.hpp"

namespace servotree::bt {
namespace {

using groot2::RequestType;

/// Requests are a few bytes; anything larger is a client to drop, not to buffer.
constexpr std::int64_t kMaxRequestBytes = 64 * 1024;
/// How often the server thread looks up from waiting to see if it should stop.
constexpr std::chrono::milliseconds kPollPeriod{50};

groot2::TreeUuid makeTreeUuid() {
  // An identity, not an experiment: it must differ between runs so that Groot2 knows a new
  // tree is being served, hence the device rather than a seed.
  std::random_device device;
  groot2::TreeUuid uuid{};
  for (auto& byte : uuid) byte = static_cast<std::uint8_t>(device() & 0xFF);
  uuid[6] = static_cast<std::uint8_t>((uuid[6] & 0x0F) | 0x40);  // RFC 4122 version 4
  uuid[8] = static_cast<std::uint8_t>((uuid[8] & 0x3F) | 0x80);  // RFC 4122 variant
  return uuid;
}

}  // namespace

struct Groot2Publisher::Impl {
  unsigned port = 0;
  TreeContext* context = nullptr;
  std::unique_ptr<StatusMirrorCell[]> mirror;
  std::vector<std::uint16_t> uids;  // in the order of the status buffer
  std::map<std::string, Blackboard::Ptr, std::less<>> blackboards;
  std::string tree_xml;
  groot2::TreeUuid uuid{};
  std::atomic<bool> running{true};
  std::atomic<std::uint64_t> served{0};
  zmq::context_t zmq_context{1};
  zmq::socket_t server{zmq_context, zmq::socket_type::rep};
  zmq::socket_t publisher{zmq_context, zmq::socket_type::pub};
  std::thread thread;

  void serve();
  std::vector<std::string> answer(const std::vector<zmq::message_t>& request);
  std::string statusBuffer() const;
  std::string blackboardDump(std::string_view names) const;
};

Groot2Publisher::Groot2Publisher(Tree& tree, unsigned port) : impl_(std::make_unique<Impl>()) {
  if (port == 0 || port > 65534) throw RuntimeError("Groot2 publisher: port " + std::to_string(port) + " is not 1 to 65534");
  Impl& impl = *impl_;
  impl.port = port;
  impl.tree_xml = groot2::instantiatedTreeXml(tree);
  impl.uuid = makeTreeUuid();

  std::uint16_t max_uid = 0;
  tree.applyVisitor([&](const TreeNode& node) {
    impl.uids.push_back(node.uid());
    max_uid = std::max(max_uid, node.uid());
  });
  impl.mirror.reset(new StatusMirrorCell[std::size_t(max_uid) + 1]());
  tree.applyVisitor([&](const TreeNode& node) {
    impl.mirror[node.uid()].store(packStatusChange(NodeStatus::IDLE, node.status()), std::memory_order_relaxed);
  });
  for (const Tree::Subtree& subtree : tree.subtrees()) impl.blackboards[groot2::instanceName(subtree)] = subtree.blackboard;

  for (auto* socket : {&impl.server, &impl.publisher}) {
    socket->set(zmq::sockopt::linger, 0);
    socket->set(zmq::sockopt::maxmsgsize, kMaxRequestBytes);
    // A client that stops reading must not hold the server thread for long.
    socket->set(zmq::sockopt::sndtimeo, 1000);
  }
  for (auto [socket, socket_port] : {std::pair{&impl.server, port}, std::pair{&impl.publisher, port + 1}}) {
    try {
      socket->bind("tcp://*:" + std::to_string(socket_port));
    } catch (const zmq::error_t& e) {
      throw RuntimeError("Groot2 publisher: cannot listen on TCP port " + std::to_string(socket_port) + ": " + e.what());
    }
  }
  impl.context = tree.context();
  impl.context->status_mirror = impl.mirror.get();
  impl.thread = std::thread([&impl] { impl.serve(); });
}

Groot2Publisher::~Groot2Publisher() {
  impl_->running = false;
  if (impl_->thread.joinable()) impl_->thread.join();
  if (impl_->context) impl_->context->status_mirror = nullptr;
}

unsigned Groot2Publisher::port() const { return impl_->port; }
std::uint64_t Groot2Publisher::requestsServed() const { return impl_->served.load(); }

void Groot2Publisher::Impl::serve() {
  while (running) {
    std::vector<zmq::message_t> request;
    try {
      zmq::pollitem_t items[] = {{server.handle(), 0, ZMQ_POLLIN, 0}};
      zmq::poll(items, 1, kPollPeriod);
      if (!(items[0].revents & ZMQ_POLLIN)) continue;
      if (!zmq::recv_multipart(server, std::back_inserter(request), zmq::recv_flags::dontwait)) continue;
    } catch (const zmq::error_t&) {
      continue;  // interrupted, or a peer that went away mid-message: wait for the next one
    }
    std::vector<std::string> reply;
    try {
      reply = answer(request);
    } catch (const std::exception& e) {
      reply = {"error", std::string("servotree could not answer: ") + e.what()};
    }
    try {
      // A REP socket must answer each request once, whatever it was.
      for (std::size_t i = 0; i < reply.size(); ++i)
        server.send(zmq::buffer(reply[i]), i + 1 < reply.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
      ++served;
    } catch (const zmq::error_t&) {
      // The client left before its reply: nothing to do.
    }
  }
}

std::vector<std::string> Groot2Publisher::Impl::answer(const std::vector<zmq::message_t>& request) {
  if (request.empty()) return {"error", "empty request"};
  const auto header = groot2::parseRequestHeader(request[0].to_string_view());
  if (!header)
    return {"error", "the first part of a request must be its 6-byte header, got " + std::to_string(request[0].size()) +
                         " bytes"};
  std::string reply_header = groot2::serializeReplyHeader(*header, uuid);
  switch (static_cast<RequestType>(header->type)) {
    case RequestType::FullTree: return {reply_header, tree_xml};
    case RequestType::Status: return {reply_header, statusBuffer()};
    case RequestType::Blackboard:
      if (request.size() != 2) return {"error", "a blackboard request has 2 parts: the header and the subtree names"};
      return {reply_header, blackboardDump(request[1].to_string_view())};
    case RequestType::HooksDump: return {reply_header, "[]"};  // there are never hooks to list
    case RequestType::RemoveAllHooks:
    case RequestType::DisableAllHooks: return {reply_header};  // nothing to remove or disable
    case RequestType::HookInsert:
    case RequestType::HookRemove:
    case RequestType::BreakpointUnlock:
    case RequestType::BreakpointReached:
      return {"error", "servotree does not support breakpoints or hooks (see docs/groot2.md)"};
    case RequestType::ToggleRecording:
    case RequestType::GetTransitions: return {"error", "servotree does not record transitions for Groot2 (use --trace)"};
  }
  return {"error", "unknown request type " + std::to_string(header->type)};
}

std::string Groot2Publisher::Impl::statusBuffer() const {
  std::string buffer;
  buffer.reserve(uids.size() * 3);
  for (std::uint16_t uid : uids) {
    const std::uint8_t packed = mirror[uid].load(std::memory_order_relaxed);
    groot2::appendStatusEntry(buffer, uid,
                              groot2::statusByte(static_cast<NodeStatus>(packed >> 4), static_cast<NodeStatus>(packed & 0x0F)));
  }
  return buffer;
}

std::string Groot2Publisher::Impl::blackboardDump(std::string_view names) const {
  std::vector<const std::pair<const std::string, Blackboard::Ptr>*> found;
  for (std::string_view name : splitString(names, ';')) {
    auto it = blackboards.find(name);
    if (it != blackboards.end()) found.push_back(&*it);
  }
  groot2::MsgpackWriter out;
  out.map(found.size());
  for (const auto* named : found) {
    out.string(named->first);
    Blackboard& board = *named->second;
    const std::vector<std::string> keys = board.getKeys();
    std::vector<std::pair<std::string, Any>> values;
    for (const std::string& key : keys) {
      if (auto entry = board.getEntry(key)) {
        std::lock_guard<std::mutex> lock(entry->mutex);
        values.emplace_back(key, entry->value);
      }
    }
    out.map(values.size());
    for (const auto& [key, value] : values) {
      out.string(key);
      out.value(value);
    }
  }
  return out.bytes();
}

}  // namespace servotree::bt
