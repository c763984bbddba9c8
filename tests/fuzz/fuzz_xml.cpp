// libFuzzer target for the XML loader: any bytes as a set of tree files (fuzz_documents.hpp:
// includes between them, repeated regions for large inputs), loaded from disk, the main tree
// instantiated and ticked a few times. Only the engine's documented exceptions may come out.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_documents.hpp"
#include "servotree/bt/factory.hpp"

namespace {

/// A folder of this fuzzing process for the files of the current input.
const std::filesystem::path& workFolder() {
  static const std::filesystem::path folder = [] {
    auto path = std::filesystem::temp_directory_path() / ("servotree_fuzz_xml_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace servotree::bt;
  const auto files = servotree::fuzz::splitFiles(std::string_view(reinterpret_cast<const char*>(data), size));
  for (std::size_t i = 0; i < servotree::fuzz::kMaxFiles; ++i) {
    const auto path = workFolder() / (std::to_string(i) + ".xml");
    if (i < files.size()) std::ofstream(path, std::ios::binary | std::ios::trunc) << files[i];
    else std::filesystem::remove(path);
  }
  try {
    BehaviorTreeFactory factory;
    factory.registerBehaviorTreeFromFile(workFolder() / "0.xml");
    // Only the main tree: instantiating every tree of a long SubTree chain would build the
    // chain's tail again for each of its trees (quadratic) and time out on inputs the limits
    // already handle.
    Tree tree = factory.createTree(factory.mainTreeId());
    // Timers (Sleep, Delay, Timeout) would make a run slow; a few ticks cover the logic.
    for (int i = 0; i < 4 && tree.tickExactlyOnce() == NodeStatus::RUNNING; ++i) {
    }
    tree.haltTree();
  } catch (const TreeLoadError&) {
  } catch (const RuntimeError&) {
  } catch (const LogicError&) {
  } catch (const ScriptError&) {
  }
  return 0;
}
