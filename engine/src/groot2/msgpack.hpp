// A MessagePack encoding of blackboard values: what Groot2 reads in the reply to a
// blackboard request ({"<subtree>": {"<key>": value, ...}, ...}).
#pragma once

#include <string>
#include <string_view>

#include "servotree/bt/any.hpp"

namespace servotree::bt::groot2 {

/// Appends MessagePack items to a byte string.
class MsgpackWriter {
 public:
  /// A map of `entries` pairs follows: key, value, key, value, ...
  void map(std::size_t entries);
  void array(std::size_t items);
  void string(std::string_view text);
  void integer(std::int64_t value);
  void real(double value);
  void boolean(bool value);
  void nil();
  /// A blackboard value: numbers, bools, text, vectors of those; other types as a string
  /// naming the type (as the blackboard's JSON does), no value as nil.
  void value(const Any& value);

  const std::string& bytes() const { return out_; }

 private:
  void header(std::uint8_t fix_base, std::size_t fix_limit, std::uint8_t code16, std::uint8_t code32, std::size_t n);
  void bigEndian(std::uint64_t value, int bytes);
  std::string out_;
};

}  // namespace servotree::bt::groot2
