// Message formats of the engine's exceptions ("FILE:LINE: message").
#include "servotree/bt/errors.hpp"

namespace servotree::bt {
namespace {
// A hostile tree can have a name of megabytes: a message is cut at limits::kMaxMessageBytes
// whatever it quotes; the places that quote input cut it shorter (limits::kMaxQuotedBytes).
using limits::kMaxMessageBytes;

std::string locate(const std::string& file, int line, const std::string& message) {
  if (line > 0) return quoteForMessage(file + ":" + std::to_string(line) + ": " + message, kMaxMessageBytes);
  return quoteForMessage(file + ": " + message, kMaxMessageBytes);
}
}  // namespace

TreeLoadError::TreeLoadError(std::string file, int line, std::string message)
    : std::runtime_error(locate(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

ScriptError::ScriptError(std::string script, std::size_t position, std::string problem)
    : std::runtime_error("script '" + excerptAround(script, position) + "': at " + std::to_string(position) + ": " +
                         toValidUtf8(problem)),
      script_(std::move(script)),
      position_(position),
      problem_(std::move(problem)) {}

}  // namespace servotree::bt
