// The script language of BehaviorTree.CPP v4, used by <Script code="..."/>, <ScriptCondition>,
// and the _skipIf/_failureIf/_successIf/_while/_onSuccess/_onFailure/_post/_onHalted attributes.
//   counter := 0; counter += 1; ok = (counter > 2) && !failed; msg := 'n=' .. counter
// Language reference: docs/scripting.md.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "servotree/bt/any.hpp"
#include "servotree/bt/blackboard.hpp"

namespace servotree::bt {

/// Enum names a script may use as integer constants (registered through the factory).
using EnumsTable = std::map<std::string, std::int64_t, std::less<>>;

/// What a script reads and writes: a blackboard (with '@' reaching its root) and the enums.
struct ScriptEnvironment {
  Blackboard::Ptr blackboard;
  std::shared_ptr<const EnumsTable> enums;
};

/// A parsed script; calling it evaluates every statement and returns the value of the last.
/// Evaluation errors (unknown variable, wrong operand types) throw RuntimeError naming the
/// script, the position and the problem.
using ScriptFunction = std::function<Any(ScriptEnvironment&)>;

/// Parses `code`. Throws ScriptError (script text, 0-based position, problem) if it is not valid.
ScriptFunction parseScript(std::string_view code);

/// The error parseScript would throw, or success; for validation without throwing.
Result validateScript(std::string_view code);

}  // namespace servotree::bt
