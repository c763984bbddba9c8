// The byte layout of Groot2's monitoring protocol (version 2), as BehaviorTree.CPP's
// groot2_protocol.h describes it. Every exchange is a multipart ZeroMQ request/reply:
//   request part 1 (6 bytes):  protocol (u8, 2), request type (u8, a letter), request id (u32)
//   reply part 1 (22 bytes):   the same 6 bytes, then the tree's 16-byte UUID
//   reply part 2:              the payload (tree XML, status buffer, blackboard msgpack, ...)
//   error reply:               two parts, "error" and a message
// Integers are little-endian. See docs/groot2.md for which requests servotree answers.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "servotree/bt/status.hpp"

namespace servotree::bt::groot2 {

inline constexpr std::uint8_t kProtocolVersion = 2;
inline constexpr std::size_t kRequestHeaderBytes = 6;
inline constexpr std::size_t kReplyHeaderBytes = kRequestHeaderBytes + 16;

/// The request types (the second byte of a request).
enum class RequestType : std::uint8_t {
  FullTree = 'T',
  Status = 'S',
  Blackboard = 'B',
  HookInsert = 'I',
  HookRemove = 'R',
  BreakpointReached = 'N',
  BreakpointUnlock = 'U',
  HooksDump = 'D',
  RemoveAllHooks = 'A',
  DisableAllHooks = 'X',
  ToggleRecording = 'r',
  GetTransitions = 't',
};

struct RequestHeader {
  std::uint8_t protocol = kProtocolVersion;
  std::uint8_t type = 0;  ///< a RequestType, or anything a client sent
  std::uint32_t id = 0;
};

using TreeUuid = std::array<std::uint8_t, 16>;

/// The header of a request, if `bytes` has the 6-byte layout; nothing otherwise.
std::optional<RequestHeader> parseRequestHeader(std::string_view bytes);
/// The 6 bytes of a request header (what a client sends).
std::string serializeRequestHeader(const RequestHeader& header);
/// The 22 bytes that start the reply to `request`: its header (protocol set to ours), then `tree`.
std::string serializeReplyHeader(const RequestHeader& request, const TreeUuid& tree);

/// The status byte Groot2 shows for a node whose last change was `previous` -> `status`:
/// the status itself (0-4), or 10 + previous for a node back to IDLE, so that Groot2 can show
/// what it finished with.
std::uint8_t statusByte(NodeStatus previous, NodeStatus status);

/// Appends a node's entry of the status buffer: uid (u16) and status byte.
void appendStatusEntry(std::string& buffer, std::uint16_t uid, std::uint8_t status);

}  // namespace servotree::bt::groot2
