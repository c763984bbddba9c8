// JSON string literals for everything servotree writes as JSON text by hand (traces, reports,
// the blackboard printer): values come from tree files, demos and nodes and may hold any bytes,
// yet every line written must parse as JSON.
#pragma once

#include <string>
#include <string_view>

namespace servotree::util {

/// `text` as a JSON string literal, quotes included: quotes, backslashes and control characters
/// escaped, every byte of invalid UTF-8 replaced by U+FFFD (util::toValidUtf8).
std::string jsonString(std::string_view text);

}  // namespace servotree::util
