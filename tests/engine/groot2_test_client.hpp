// Groot2's side of the Groot2 protocol, for the tests that talk to a publisher: request headers,
// a request socket with a bounded wait, and the status reply decoded. Used by the publisher's
// own test (tests/engine) and by the `run --groot2` test of the command (tests/cli).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <zmq.hpp>
#include <zmq_addon.hpp>

namespace servotree::groot2_tests {

/// A request header as Groot2 writes it: protocol 2, type, id (little-endian u32).
inline std::string header(char type, std::uint32_t id) {
  std::string out{char(2), type};
  for (int shift = 0; shift < 32; shift += 8) out.push_back(char((id >> shift) & 0xFF));
  return out;
}

/// One request socket to a publisher's reply port on this machine.
class Groot2Client {
 public:
  explicit Groot2Client(unsigned port) : port_(port) { connect(); }

  /// The reply's parts, or none if no reply came within `wait_ms` (so that a hang fails a test
  /// instead of blocking it). After a missed reply the socket is made anew: a request socket
  /// that got no reply cannot send again.
  std::vector<std::string> request(const std::vector<std::string>& parts, int wait_ms = 5000) {
    std::vector<zmq::const_buffer> buffers;
    for (const auto& part : parts) buffers.push_back(zmq::buffer(part));
    zmq::send_multipart(*socket_, buffers);
    socket_->set(zmq::sockopt::rcvtimeo, wait_ms);
    std::vector<zmq::message_t> reply;
    if (!zmq::recv_multipart(*socket_, std::back_inserter(reply))) {
      connect();
      return {};
    }
    std::vector<std::string> out;
    for (const auto& part : reply) out.push_back(part.to_string());
    return out;
  }

 private:
  void connect() {
    socket_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::req);
    socket_->set(zmq::sockopt::linger, 0);
    socket_->connect("tcp://127.0.0.1:" + std::to_string(port_));
  }

  unsigned port_;
  zmq::context_t context_;
  std::unique_ptr<zmq::socket_t> socket_;
};

/// uid -> status byte of a status reply's payload (3 bytes per node: uid little-endian, status).
inline std::map<std::uint16_t, std::uint8_t> statusesOf(const std::string& payload) {
  std::map<std::uint16_t, std::uint8_t> out;
  for (std::size_t i = 0; i + 3 <= payload.size(); i += 3)
    out[std::uint16_t(std::uint8_t(payload[i]) | std::uint8_t(payload[i + 1]) << 8)] = std::uint8_t(payload[i + 2]);
  return out;
}

}  // namespace servotree::groot2_tests
