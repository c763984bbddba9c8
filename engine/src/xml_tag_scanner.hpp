// Finds the first closing tag that does not match its open element, so a mismatch is reported
// at the closing tag's line (tinyxml2 reports the line where the open element started).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace servotree::bt::xml {

struct TagMismatch {
  int line = 0;              ///< line of the offending closing tag
  std::string closing_name;  ///< what it closes
  std::string open_name;     ///< what was open ("" if nothing was)
  int open_line = 0;
};

std::optional<TagMismatch> findTagMismatch(std::string_view text);

}  // namespace servotree::bt::xml
