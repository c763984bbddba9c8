// Strings that are numbers, as the script language reads them: a literal given to a SubTree
// port arrives as text, and BehaviorTree.CPP lets such text take part in arithmetic and
// comparisons as the number it spells.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "servotree/bt/any.hpp"

namespace servotree::bt::script {

/// The number `text` spells if all of it, apart from surrounding spaces, is a finite decimal
/// number: "12", " 5 ", "-1.5e3" are numbers; "3 apples", "+5", "0x10", "nan" and "" are not.
/// Whole numbers without '.' or exponent come back as int64, the others as double.
std::optional<Any> numberInText(std::string_view text);

/// Text for a computed number stored back into an entry that holds text: integers and whole
/// reals (up to 2^53) without a fraction ("6"), other reals in their shortest form ("2.5").
std::string numberAsEntryText(const Any& number);

}  // namespace servotree::bt::script
