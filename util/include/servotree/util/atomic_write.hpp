// Files that are either the old text or the whole new one, never half of either: the pool
// index, evaluation records and summaries are rewritten while other processes may read them,
// and a run may be killed at any moment.
#pragma once

#include <filesystem>
#include <string_view>

namespace servotree::util {

/// Writes `text` to `file` through a hidden temporary sibling (".NAME.tmp-PID"), flushed to the
/// disk (fsync) and then renamed over `file`, so that after a crash or a power cut `file` holds
/// the old text or the new one. Creates the parent folder. Throws std::runtime_error naming the
/// file and the reason when it cannot; the temporary file is removed then.
void writeFileAtomically(const std::filesystem::path& file, std::string_view text);

/// The hidden temporary sibling writeFileAtomically() uses for `file` in this process.
std::filesystem::path temporarySibling(const std::filesystem::path& file);

}  // namespace servotree::util
