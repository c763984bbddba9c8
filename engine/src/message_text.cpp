// Making user input fit to print: valid UTF-8 (so a terminal, a JSON reader or a log viewer
// never sees a broken sequence) and short enough to read (see errors.hpp).
#include "servotree/bt/errors.hpp"
#include "servotree/util/utf8.hpp"

namespace servotree::bt {

std::size_t validUtf8Prefix(std::string_view text, std::size_t max_bytes) { return util::validUtf8Prefix(text, max_bytes); }

std::string toValidUtf8(std::string_view text) { return util::toValidUtf8(text); }

std::string quoteForMessage(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return toValidUtf8(text);
  // Cut on a character boundary of the valid prefix so the cut never splits a sequence.
  std::size_t cut = validUtf8Prefix(text, max_bytes);
  if (cut == 0) cut = max_bytes;
  return toValidUtf8(text.substr(0, cut)) + "... (" + std::to_string(text.size()) + " bytes)";
}

std::string excerptAround(std::string_view text, std::size_t position, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return toValidUtf8(text);
  // Show what leads up to the position and a little of what follows it.
  const std::size_t before = max_bytes * 2 / 3;
  const std::size_t start = position > before ? position - before : 0;
  std::string_view piece = text.substr(start, max_bytes);
  std::string out = start > 0 ? "..." : "";
  out += toValidUtf8(piece);
  if (start + piece.size() < text.size()) out += "...";
  return out + " (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace servotree::bt
