// Evaluation of a parsed script against a blackboard and an enums table.
#pragma once

#include "script/ast.hpp"
#include "servotree/bt/limits.hpp"
#include "servotree/bt/script.hpp"

namespace servotree::bt::script {

/// Longest string a script may build (by '..', '+' or '+='); longer is a RuntimeError, so
/// that a script doubling a string in a loop of statements cannot exhaust memory.
inline constexpr std::size_t kMaxStringLength = limits::kMaxLiteralBytes;

/// Evaluates every statement in order and returns the value of the last one.
/// Throws RuntimeError "script '<text>': at <position>: <problem>".
Any evaluate(const Program& program, ScriptEnvironment& env);

}  // namespace servotree::bt::script
