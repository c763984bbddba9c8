// Readable type names: the common ones spelled as a user writes them, others demangled.
#include "servotree/bt/demangle.hpp"

#include <cxxabi.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "servotree/bt/ports.hpp"
#include "servotree/bt/status.hpp"

namespace servotree::bt {

std::string demangle(std::type_index type) {
  static const std::map<std::type_index, std::string> friendly = {
      {typeid(std::string), "std::string"},
      {typeid(std::vector<int>), "std::vector<int>"},
      {typeid(std::vector<double>), "std::vector<double>"},
      {typeid(std::vector<bool>), "std::vector<bool>"},
      {typeid(std::vector<std::string>), "std::vector<std::string>"},
      {typeid(AnyTypeAllowed), "AnyTypeAllowed"},
      {typeid(Any), "Any"},
      {typeid(NodeStatus), "NodeStatus"},
  };
  if (auto it = friendly.find(type); it != friendly.end()) return it->second;
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

}  // namespace servotree::bt
