// The syntax tree of a parsed script: one Node type with a kind, so that the evaluator is a
// single switch. Trees are immutable after parsing and shared by every copy of a
// ScriptFunction; their depth is bounded by the parser (kMaxDepth), which bounds the
// recursion of evaluation and destruction too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "servotree/bt/any.hpp"
#include "servotree/bt/limits.hpp"

namespace servotree::bt::script {

/// Deepest expression tree (and deepest parenthesis nesting) a script may have.
inline constexpr std::size_t kMaxDepth = limits::kMaxScriptNesting;

enum class NodeKind : std::uint8_t {
  Literal,     // value
  Name,        // name: an enum constant or a blackboard variable ("@x": root blackboard)
  Unary,       // op, children[0]
  Binary,      // op, children[0], children[1]
  Comparison,  // children[0] ops[0] children[1] ops[1] children[2] ... (chained)
  Ternary,     // children[0] ? children[1] : children[2]
  Assignment,  // name op children[0]
};

enum class Op : std::uint8_t {
  None,
  // unary
  Negate, Complement, Not,
  // binary
  Add, Subtract, Multiply, Divide, Concat, BitAnd, BitOr, BitXor, And, Or,
  // comparison
  Equal, NotEqual, Less, LessEqual, Greater, GreaterEqual,
  // assignment
  Create, Assign, AddAssign, SubtractAssign, MultiplyAssign, DivideAssign,
};

/// How the operator is written in a script ("+", ":=").
const char* spell(Op op);

struct Node {
  NodeKind kind;
  Op op = Op::None;
  std::size_t position = 0;  // of the operator (operators) or of the first character (atoms)
  std::size_t start = 0;     // of the first character of the whole expression
  std::size_t depth = 1;     // 1 + the depth of the deepest child
  Any value;                 // Literal
  std::string name;          // Name, Assignment (the variable written)
  std::size_t name_position = 0;  // Assignment: where the variable is written
  std::vector<std::unique_ptr<Node>> children;
  std::vector<std::pair<Op, std::size_t>> comparisons;  // Comparison: operator and its position
};

/// The statements of a script, evaluated in order.
struct Program {
  std::string text;
  std::vector<std::unique_ptr<Node>> statements;
};

}  // namespace servotree::bt::script
