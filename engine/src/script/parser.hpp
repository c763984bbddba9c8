// Parser of the script language: tokens to a Program (see ast.hpp), or a ScriptError with
// the exact position of the problem.
#pragma once

#include <memory>
#include <string_view>

#include "script/ast.hpp"

namespace servotree::bt::script {

/// Parses `code`. Throws ScriptError (never anything else, except std::bad_alloc).
std::shared_ptr<const Program> parse(std::string_view code);

}  // namespace servotree::bt::script
