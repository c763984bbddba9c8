#include "servotree/nodes/task_plugin.hpp"

#include <dlfcn.h>

namespace servotree::nodes {

void loadTaskPlugin(bt::BehaviorTreeFactory& factory, const std::filesystem::path& library,
                    const TaskContextPtr& context) {
  const std::string path = library.string();
  if (!context) throw bt::RuntimeError("task plugin '" + path + "': the task context is null");
  std::error_code ec;
  if (!std::filesystem::exists(library, ec)) throw bt::RuntimeError("plugin '" + path + "': file not found");
  // A path without a '/' would make dlopen search the system library path instead.
  const std::string open_path = library.has_parent_path() ? path : "./" + path;
  // Never closed: nodes built from the plugin may outlive this call and the factory.
  void* handle = dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw bt::RuntimeError("plugin '" + path + "': cannot load: " + dlerror());
  using TaskEntry = void (*)(bt::BehaviorTreeFactory&, const TaskContextPtr&);
  if (auto entry = reinterpret_cast<TaskEntry>(dlsym(handle, "servotree_register_task_nodes"))) {
    try {
      entry(factory, context);
    } catch (const std::exception& e) {
      throw bt::RuntimeError("plugin '" + path + "': " + e.what());
    }
    return;
  }
  if (!dlsym(handle, "servotree_register_nodes"))
    throw bt::RuntimeError("plugin '" + path +
                           "': no entry point servotree_register_task_nodes or servotree_register_nodes (define one "
                           "with SERVOTREE_REGISTER_TASK_NODES(factory, context) { ... } or "
                           "SERVOTREE_REGISTER_NODES(factory) { ... })");
  factory.registerFromPlugin(library);
}

}  // namespace servotree::nodes
