// JSON string literals for the trace and the blackboard printer. Values come from tree files
// and nodes and may hold any bytes; every line written must still parse as JSON, so invalid
// UTF-8 becomes U+FFFD and control characters are escaped.
#include "json_text.hpp"

#include <cstdio>

#include "servotree/bt/errors.hpp"

namespace servotree::bt::detail {

std::string jsonQuote(std::string_view raw) {
  // The common case (already valid) costs one scan; only broken text is copied to repair it.
  std::string repaired;
  std::string_view text = raw;
  if (validUtf8Prefix(raw) != raw.size()) {
    repaired = toValidUtf8(raw);
    text = repaired;
  }
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

}  // namespace servotree::bt::detail
