// libFuzzer target for the script language: parses arbitrary bytes as a script and, if they
// parse, runs the script twice against a fresh blackboard holding a few typed entries and
// enums (so that assignments to typed entries, '@' and enum lookups are reached too).
// Only the documented exceptions are caught: ScriptError from parsing and RuntimeError from
// evaluation. Anything else escaping (another exception, a crash, a sanitizer report, a hang)
// is a finding.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "servotree/bt/blackboard.hpp"
#include "servotree/bt/errors.hpp"
#include "servotree/bt/script.hpp"

namespace {

using namespace servotree::bt;

std::shared_ptr<const EnumsTable> makeEnums() {
  auto enums = std::make_shared<EnumsTable>();
  (*enums)["RED"] = 1;
  (*enums)["BLUE"] = 3;
  (*enums)["BIG"] = INT64_MAX;
  return enums;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::shared_ptr<const EnumsTable> enums = makeEnums();
  const std::string_view code(reinterpret_cast<const char*>(data), size);

  ScriptFunction script;
  try {
    script = parseScript(code);
  } catch (const ScriptError&) {
    // validateScript must agree with parseScript.
    if (validateScript(code)) __builtin_trap();
    return 0;
  }
  if (!validateScript(code)) __builtin_trap();

  auto root = Blackboard::create();
  auto board = Blackboard::create(root);
  board->addSubtreeRemapping("remapped", "r");
  root->set<int>("r", 7);
  board->set<int>("i", 3);
  board->set<double>("d", 0.5);
  board->set<std::uint8_t>("u8", 200);
  board->set<bool>("flag", true);
  board->set("s", std::string("text"));
  board->set("v", std::vector<int>{1, 2, 3});
  board->createEntry("empty", TypeInfo::create<int>());
  root->set("@g", 1.5);

  ScriptEnvironment env{board, enums};
  for (int run = 0; run < 2; ++run) {
    try {
      const Any result = script(env);
      (void)result.kind();
    } catch (const RuntimeError&) {
    }
  }
  return 0;
}
