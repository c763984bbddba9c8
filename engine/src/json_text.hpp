// JSON string escaping shared by the blackboard printer and the trace logger.
#pragma once

#include <string>
#include <string_view>

namespace servotree::bt::detail {

/// `text` as a JSON string literal, quotes included; invalid UTF-8 becomes U+FFFD.
std::string jsonQuote(std::string_view text);

}  // namespace servotree::bt::detail
