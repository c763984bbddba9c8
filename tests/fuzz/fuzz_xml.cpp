// libFuzzer target for the XML loader: any bytes as a tree document, loaded, instantiated and
// ticked a few times. Only the engine's documented exceptions may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "servotree/bt/factory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace servotree::bt;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    BehaviorTreeFactory factory;
    factory.registerBehaviorTreeFromText(xml);
    for (const auto& id : factory.registeredBehaviorTrees()) {
      Tree tree = factory.createTree(id);
      // Timers (Sleep, Delay, Timeout) would make a run slow; a few ticks cover the logic.
      for (int i = 0; i < 4 && tree.tickExactlyOnce() == NodeStatus::RUNNING; ++i) {
      }
      tree.haltTree();
    }
  } catch (const TreeLoadError&) {
  } catch (const RuntimeError&) {
  } catch (const LogicError&) {
  } catch (const ScriptError&) {
  }
  return 0;
}
