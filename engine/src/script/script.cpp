// The public entry points of the script language (servotree/bt/script.hpp): parse once,
// evaluate many times. The parsed program is immutable and shared by every copy of the
// returned function, so a ScriptFunction may be copied and called from several threads.
#include "servotree/bt/script.hpp"

#include "script/evaluator.hpp"
#include "script/parser.hpp"

namespace servotree::bt {

ScriptFunction parseScript(std::string_view code) {
  std::shared_ptr<const script::Program> program = script::parse(code);
  return [program](ScriptEnvironment& env) { return script::evaluate(*program, env); };
}

Result validateScript(std::string_view code) {
  try {
    script::parse(code);
    return {};
  } catch (const ScriptError& error) {
    return unexpected(error.what());
  }
}

}  // namespace servotree::bt
