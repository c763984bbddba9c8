// MessagePack encoding (see msgpack.hpp); the format is https://msgpack.org's specification.
#include "groot2/msgpack.hpp"

#include <cstring>
#include <vector>

#include "servotree/bt/errors.hpp"

namespace servotree::bt::groot2 {

void MsgpackWriter::bigEndian(std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out_.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

void MsgpackWriter::header(std::uint8_t fix_base, std::size_t fix_limit, std::uint8_t code16, std::uint8_t code32,
                           std::size_t n) {
  if (n < fix_limit) {
    out_.push_back(static_cast<char>(fix_base | n));
  } else if (n <= 0xFFFF) {
    out_.push_back(static_cast<char>(code16));
    bigEndian(n, 2);
  } else {
    out_.push_back(static_cast<char>(code32));
    bigEndian(n, 4);
  }
}

void MsgpackWriter::map(std::size_t entries) { header(0x80, 16, 0xDE, 0xDF, entries); }
void MsgpackWriter::array(std::size_t items) { header(0x90, 16, 0xDC, 0xDD, items); }

void MsgpackWriter::string(std::string_view raw) {
  // MessagePack strings are UTF-8; a value with broken bytes is repaired first.
  const std::string text = toValidUtf8(raw);
  if (text.size() < 32) {
    out_.push_back(static_cast<char>(0xA0 | text.size()));
  } else if (text.size() <= 0xFF) {
    out_.push_back(static_cast<char>(0xD9));
    bigEndian(text.size(), 1);
  } else {
    header(0, 0, 0xDA, 0xDB, text.size());
  }
  out_.append(text);
}

void MsgpackWriter::integer(std::int64_t value) {
  if (value >= 0 && value < 128) {
    out_.push_back(static_cast<char>(value));
  } else if (value < 0 && value >= -32) {
    out_.push_back(static_cast<char>(static_cast<std::int8_t>(value)));
  } else {
    out_.push_back(static_cast<char>(0xD3));  // int 64
    bigEndian(static_cast<std::uint64_t>(value), 8);
  }
}

void MsgpackWriter::real(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  out_.push_back(static_cast<char>(0xCB));  // float 64
  bigEndian(bits, 8);
}

void MsgpackWriter::boolean(bool value) { out_.push_back(static_cast<char>(value ? 0xC3 : 0xC2)); }
void MsgpackWriter::nil() { out_.push_back(static_cast<char>(0xC0)); }

void MsgpackWriter::value(const Any& value) {
  switch (value.kind()) {
    case Any::Kind::Empty: nil(); return;
    case Any::Kind::Integer:
      if (value.isBool()) boolean(value.integerValue() != 0);
      else integer(value.integerValue());
      return;
    case Any::Kind::Real: real(value.realValue()); return;
    case Any::Kind::String: string(value.stringValue()); return;
    case Any::Kind::Other: break;
  }
  auto list = [&](const auto& items) {
    array(items.size());
    for (const auto& item : items) this->value(Any(item));
  };
  if (auto* v = value.castPtr<std::vector<int>>()) return list(*v);
  if (auto* v = value.castPtr<std::vector<double>>()) return list(*v);
  if (auto* v = value.castPtr<std::vector<std::string>>()) return list(*v);
  if (auto* v = value.castPtr<std::vector<bool>>()) {
    array(v->size());
    for (bool item : *v) boolean(item);
    return;
  }
  string("<" + value.typeName() + ">");
}

}  // namespace servotree::bt::groot2
