// Text made safe to print and to write as JSON: valid UTF-8, so a terminal, a JSON reader or a
// log viewer never sees a broken sequence.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace servotree::util {

/// Length of the longest prefix of `text`, at most `max_bytes` long, that is valid UTF-8
/// (RFC 3629: overlong forms, surrogates and code points past U+10FFFF are invalid), cut on a
/// character boundary.
std::size_t validUtf8Prefix(std::string_view text, std::size_t max_bytes = std::string_view::npos);

/// `text` with every byte that is not part of a valid UTF-8 sequence replaced by U+FFFD (one
/// replacement per byte, so the output's length stays predictable).
std::string toValidUtf8(std::string_view text);

}  // namespace servotree::util
