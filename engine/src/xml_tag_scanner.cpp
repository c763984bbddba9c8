#include "xml_tag_scanner.hpp"

#include <algorithm>
#include <cctype>
#include <utility>
#include <vector>

namespace servotree::bt::xml {
namespace {
bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
}
}  // namespace

std::optional<TagMismatch> findTagMismatch(std::string_view text) {
  std::vector<std::pair<std::string, int>> open;
  int line = 1;
  std::size_t i = 0;
  // Advances to just past `terminator`, counting lines; false if it never comes.
  auto skipPast = [&](std::string_view terminator) {
    const std::size_t end = text.find(terminator, i);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end + terminator.size();
    line += static_cast<int>(std::count(text.begin() + i, text.begin() + stop, '\n'));
    i = stop;
    return end != std::string_view::npos;
  };
  while (i < text.size()) {
    if (text[i] != '<') {
      if (text[i] == '\n') ++line;
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      if (!skipPast("-->")) return std::nullopt;
      continue;
    }
    if (text.compare(i, 9, "<![CDATA[") == 0) {
      if (!skipPast("]]>")) return std::nullopt;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      if (!skipPast(">")) return std::nullopt;
      continue;
    }
    const bool closing = i + 1 < text.size() && text[i + 1] == '/';
    std::size_t name_start = i + (closing ? 2 : 1);
    std::size_t name_end = name_start;
    while (name_end < text.size() && isNameChar(text[name_end])) ++name_end;
    const std::string name(text.substr(name_start, name_end - name_start));
    const int tag_line = line;
    // Skip the rest of the tag; quoted attribute values may hold '>' and raw '<'.
    i = name_end;
    char quote = 0;
    bool self_closing = false;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') ++line;
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        self_closing = i > 0 && text[i - 1] == '/';
        ++i;
        break;
      }
      ++i;
    }
    if (name.empty()) continue;
    if (closing) {
      if (open.empty() || open.back().first != name) {
        TagMismatch mismatch{tag_line, name, open.empty() ? "" : open.back().first, open.empty() ? 0 : open.back().second};
        return mismatch;
      }
      open.pop_back();
    } else if (!self_closing) {
      open.emplace_back(name, tag_line);
    }
  }
  return std::nullopt;
}

}  // namespace servotree::bt::xml
