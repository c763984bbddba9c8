// The limits the engine puts on what a tree file may ask of it, so that no file, however
// hostile, crashes or hangs the executive. Each is documented in docs/trees.md ("Limits");
// a tree that passes one gets a TreeLoadError naming the file, the line and the limit.
#pragma once

#include <cstddef>

namespace servotree::bt::limits {

/// Largest tree document, read from a file (the main one or an <include>d one) or given as
/// text. Real trees are a few hundred kilobytes at most.
inline constexpr std::size_t kMaxDocumentBytes = std::size_t{16} << 20;

/// Longest attribute value or element text in a document, and longest string a script may
/// build: one limit for every string a tree can bring in.
inline constexpr std::size_t kMaxLiteralBytes = std::size_t{1} << 20;

/// Deepest chain of <include>s (a includes b includes c ...); each file is read once per
/// document however often it is included.
inline constexpr int kMaxIncludeDepth = 64;

/// Deepest node of an instantiated tree, counted from the root through every SubTree. Building
/// and ticking a tree recurse once per level, so this bounds the stack they use.
inline constexpr int kMaxTreeDepth = 1000;

/// Most text an instantiated tree may keep: the names, paths, port values and condition
/// scripts of all its node instances. A SubTree used many times copies its text each time,
/// so a small file could otherwise ask for many gigabytes.
inline constexpr std::size_t kMaxTreeTextBytes = std::size_t{64} << 20;

/// Most nodes in one tree (Groot2 and the trace name nodes by a 16-bit uid; 0 is unused).
inline constexpr std::size_t kMaxTreeNodes = 65534;

/// Deepest nesting of a script expression (parentheses, operators).
inline constexpr std::size_t kMaxScriptNesting = 256;

/// Longest piece of the user's input (a value, a script, a name) quoted in an error message.
inline constexpr std::size_t kMaxQuotedBytes = 120;

/// Longest error message, whatever it quotes.
inline constexpr std::size_t kMaxMessageBytes = 4096;

}  // namespace servotree::bt::limits
