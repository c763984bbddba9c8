// Byte layout of Groot2's protocol (see protocol.hpp).
#include "groot2/protocol.hpp"

namespace servotree::bt::groot2 {
namespace {

void putU32(std::string& out, std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<char>((value >> shift) & 0xFF));
}

std::uint32_t getU32(std::string_view bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = value << 8 | static_cast<std::uint8_t>(bytes[offset + std::size_t(i)]);
  return value;
}

}  // namespace

std::optional<RequestHeader> parseRequestHeader(std::string_view bytes) {
  if (bytes.size() != kRequestHeaderBytes) return std::nullopt;
  RequestHeader header;
  header.protocol = static_cast<std::uint8_t>(bytes[0]);
  header.type = static_cast<std::uint8_t>(bytes[1]);
  header.id = getU32(bytes, 2);
  return header;
}

std::string serializeRequestHeader(const RequestHeader& header) {
  std::string out;
  out.push_back(static_cast<char>(header.protocol));
  out.push_back(static_cast<char>(header.type));
  putU32(out, header.id);
  return out;
}

std::string serializeReplyHeader(const RequestHeader& request, const TreeUuid& tree) {
  RequestHeader reply = request;
  reply.protocol = kProtocolVersion;
  std::string out = serializeRequestHeader(reply);
  for (std::uint8_t byte : tree) out.push_back(static_cast<char>(byte));
  return out;
}

std::uint8_t statusByte(NodeStatus previous, NodeStatus status) {
  if (status == NodeStatus::IDLE && previous != NodeStatus::IDLE) return static_cast<std::uint8_t>(10 + static_cast<int>(previous));
  return static_cast<std::uint8_t>(status);
}

void appendStatusEntry(std::string& buffer, std::uint16_t uid, std::uint8_t status) {
  buffer.push_back(static_cast<char>(uid & 0xFF));
  buffer.push_back(static_cast<char>(uid >> 8));
  buffer.push_back(static_cast<char>(status));
}

}  // namespace servotree::bt::groot2
