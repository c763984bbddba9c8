// Human-readable C++ type names for error messages and node models.
#pragma once

#include <string>
#include <typeindex>

namespace servotree::bt {

/// "int", "std::string", "std::vector<double>"; friendly names for the common types.
std::string demangle(std::type_index type);

}  // namespace servotree::bt
