// Evaluation of the script language, with BehaviorTree.CPP 4.x's value rules:
//  - literals keep their type (42 is an integer, 4.2 a real, 'x' a string, true a bool);
//    enum names are integers;
//  - the arithmetic and bitwise operators compute in double and yield reals (as BT.CPP does,
//    so "x := 1 + 2" stores 3.0); bitwise operands must be whole numbers;
//  - comparisons, '&&', '||' and '!' yield bools; '&&'/'||' take 0/1 operands only and
//    evaluate both sides (no short circuit), chained comparisons stop at the first false;
//  - a string that is all a decimal number ("3", " 2.5 ", as literals given to SubTree ports
//    arrive) takes part in arithmetic, bitwise and logic operators as that number; '+' between
//    two strings still joins them; integer text beyond 2^53 is an error (a double would round it);
//  - '==' between reals allows the float epsilon; a string compared with a number is read as
//    a number ('true'/'false' and enum names included); two strings that are both numbers
//    compare as numbers;
//  - 'x op= n' on an entry holding numeric text computes with the number and stores text;
//  - writing an existing entry keeps its type: numbers are converted if they fit, text is read
//    as a number for a number entry, strings stay strings; strongly typed entries (declared by
//    a port) are converted by the blackboard itself.
#include "script/evaluator.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "script/number_text.hpp"
#include "servotree/bt/convert.hpp"
#include "servotree/bt/errors.hpp"

namespace servotree::bt::script {
namespace {

/// A value as an error message names it: "the integer 3", "the string 'abc'".
std::string describe(const Any& value) {
  switch (value.kind()) {
    case Any::Kind::Empty: return "no value";
    case Any::Kind::Integer:
      if (value.isBool()) return std::string("the bool ") + (value.integerValue() ? "true" : "false");
      return "the integer " + std::to_string(value.integerValue());
    case Any::Kind::Real: return "the real " + formatReal(value.realValue());
    case Any::Kind::String: {
      const std::string& text = value.stringValue();
      return "the string '" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "'";
    }
    case Any::Kind::Other: return "a value of type " + value.typeName();
  }
  return "a value";
}

/// What kind of value a variable holds, for "which holds ..." messages.
std::string kindName(const Any& value) {
  switch (value.kind()) {
    case Any::Kind::Empty: return "no value";
    case Any::Kind::Integer: return value.isBool() ? "a bool" : "an integer (" + value.typeName() + ")";
    case Any::Kind::Real: return "a real (" + value.typeName() + ")";
    case Any::Kind::String: return "a string";
    case Any::Kind::Other: return "a value of type " + value.typeName();
  }
  return "a value";
}

/// A number as '..' and '+=' write it into text: std::to_string, as BT.CPP does ("2.500000").
std::string numberText(const Any& value) {
  return value.isIntegral() ? std::to_string(value.integerValue()) : std::to_string(value.realValue());
}

constexpr double kTwoTo63 = 9223372036854775808.0;

template <typename T>
bool tryAs(std::type_index target, const Any& number, Expected<Any>& out) {
  if (target != typeid(T)) return false;
  auto converted = number.tryCast<T>();
  out = converted ? Expected<Any>(Any(converted.value())) : Expected<Any>(unexpected(converted.error()));
  return true;
}

/// False if the real `value` cannot become an integer of a 64-bit type `target`.
/// Any's own range check compares with max() converted to double, which rounds up to 2^63
/// (2^64), so exactly that value would reach an undefined cast; the script keeps it away.
bool realFits64(double value, std::type_index target) {
  if (target == typeid(unsigned long) || target == typeid(unsigned long long))
    return value >= 0.0 && value < 2.0 * kTwoTo63;
  return value >= -kTwoTo63 && value < kTwoTo63;
}

/// `number` converted to the arithmetic type `target` (the type an entry already holds).
Expected<Any> numberAs(std::type_index target, const Any& number, bool integral_target) {
  if (integral_target && number.kind() == Any::Kind::Real && !realFits64(number.realValue(), target))
    return unexpected("out of the range of " + demangle(target));
  Expected<Any> out = unexpected("unsupported type");
  if (tryAs<bool>(target, number, out) || tryAs<char>(target, number, out) ||
      tryAs<signed char>(target, number, out) || tryAs<unsigned char>(target, number, out) ||
      tryAs<short>(target, number, out) || tryAs<unsigned short>(target, number, out) ||
      tryAs<int>(target, number, out) || tryAs<unsigned>(target, number, out) ||
      tryAs<long>(target, number, out) || tryAs<unsigned long>(target, number, out) ||
      tryAs<long long>(target, number, out) || tryAs<unsigned long long>(target, number, out) ||
      tryAs<float>(target, number, out) || tryAs<double>(target, number, out))
    return out;
  // An enum or other integer-like type we cannot name here: keep the number as int64.
  if (integral_target) {
    auto converted = number.tryCast<std::int64_t>();
    if (!converted) return unexpected(converted.error());
    return Any(converted.value());
  }
  auto converted = number.tryCast<double>();
  if (!converted) return unexpected(converted.error());
  return Any(converted.value());
}

class Evaluator {
 public:
  Evaluator(const Program& program, ScriptEnvironment& env) : program_(program), env_(env) {}

  Any run() {
    Any last;
    for (const auto& statement : program_.statements) last = eval(*statement);
    return last;
  }

 private:
  [[noreturn]] void fail(std::size_t position, const std::string& problem) const {
    throw RuntimeError("script '" + excerptAround(program_.text, position) + "': at " + std::to_string(position) + ": " + problem);
  }

  Any eval(const Node& node) {
    switch (node.kind) {
      case NodeKind::Literal: return node.value;
      case NodeKind::Name: return readName(node);
      case NodeKind::Unary: return unary(node);
      case NodeKind::Binary: return binary(node);
      case NodeKind::Comparison: return comparison(node);
      case NodeKind::Ternary: return ternary(node);
      case NodeKind::Assignment: return assignment(node);
    }
    fail(node.position, "internal error: unknown node");
  }

  // ---- names --------------------------------------------------------------------------

  Blackboard& blackboard(std::size_t position, const std::string& name) const {
    if (!env_.blackboard) fail(position, "variable '" + name + "' does not exist (the script has no blackboard)");
    return *env_.blackboard;
  }

  // Enum names win over blackboard variables, as in BT.CPP.
  Any readName(const Node& node) {
    if (env_.enums) {
      if (auto it = env_.enums->find(node.name); it != env_.enums->end()) return Any(it->second);
    }
    auto entry = blackboard(node.position, node.name).getEntry(node.name);
    if (!entry) fail(node.position, "variable '" + node.name + "' does not exist");
    std::lock_guard<std::mutex> lock(entry->mutex);
    return entry->value;  // may be empty: an error only where an operator needs the value
  }

  /// Fails if `value` (computed by `operand`) is empty, naming the variable if it is one.
  /// `what` makes the description of the operand, only when it is needed: scripts in
  /// preconditions run on every tick, so the success path builds no strings.
  template <typename What>
  void requireValue(const Any& value, const Node& operand, std::size_t op_position, What what) {
    if (!value.empty()) return;
    if (operand.kind == NodeKind::Name) fail(operand.position, "variable '" + operand.name + "' has no value yet");
    fail(op_position, what() + " has no value");
  }

  // ---- operators ----------------------------------------------------------------------

  /// `value` as an operand of an arithmetic operator: numbers as they are, a string that is
  /// a number as that number, anything else unchanged (the operator then names it).
  Any arithmeticOperand(Any value, std::size_t position) const {
    if (!value.isString()) return value;
    auto number = numberInText(value.stringValue());
    if (!number) return value;
    constexpr std::int64_t kTwoTo53 = std::int64_t{1} << 53;
    if (number->isIntegral() && (number->integerValue() > kTwoTo53 || number->integerValue() < -kTwoTo53))
      fail(position, describe(value) + " holds an integer too large to compute with exactly");
    return *number;
  }

  Any unary(const Node& node) {
    const Node& operand = *node.children[0];
    const Any value = arithmeticOperand(eval(operand), node.position);
    requireValue(value, operand, node.position, [&] { return std::string("the operand of '") + spell(node.op) + "'"; });
    if (!value.isNumber())
      fail(node.position, std::string("'") + spell(node.op) + "' needs a number, not " + describe(value));
    switch (node.op) {
      case Op::Negate: return Any(-value.realValue());
      case Op::Complement: {
        // BT.CPP truncates a real operand; out of the int64 range (or NaN) is an error.
        const double real = value.realValue();
        if (!value.isIntegral() && !(real >= -kTwoTo63 && real < kTwoTo63))
          fail(node.position, "'~' needs an integer, not " + describe(value));
        const std::int64_t integer = value.isIntegral() ? value.integerValue() : static_cast<std::int64_t>(real);
        return Any(static_cast<double>(~integer));
      }
      case Op::Not: return Any(value.isIntegral() ? value.integerValue() == 0 : value.realValue() == 0.0);
      default: break;
    }
    fail(node.position, "internal error: unknown unary operator");
  }

  std::int64_t integerOperand(const Any& value, const Node& node, const char* side) {
    if (value.isIntegral()) return value.integerValue();
    const double real = value.realValue();
    if (std::floor(real) == real && real >= -kTwoTo63 && real < kTwoTo63) return static_cast<std::int64_t>(real);
    fail(node.position, std::string("'") + spell(node.op) + "' needs integers; the " + side + " operand is " +
                            describe(value));
  }

  bool boolOperand(const Any& value, const Node& node, const char* side) {
    const double real = value.realValue();
    if (real == 0.0) return false;
    if (real == 1.0) return true;
    fail(node.position, std::string("'") + spell(node.op) + "' needs booleans (0 or 1); the " + side +
                            " operand is " + describe(value));
  }

  Any checkedString(std::string text, std::size_t position) const {
    if (text.size() > kMaxStringLength)
      fail(position, "the resulting string would be longer than " + std::to_string(kMaxStringLength) +
                         " characters");
    return Any(std::move(text));
  }

  Any binary(const Node& node) {
    // Both sides are evaluated before the operator looks at them (BT.CPP has no short circuit).
    Any left = eval(*node.children[0]);
    Any right = eval(*node.children[1]);
    const std::string_view op = spell(node.op);
    const bool joins = node.op == Op::Concat || (node.op == Op::Add && left.isString() && right.isString());
    if (!joins) {
      left = arithmeticOperand(std::move(left), node.position);
      right = arithmeticOperand(std::move(right), node.position);
    }
    requireValue(left, *node.children[0], node.position,
                 [&] { return "the left operand of '" + std::string(op) + "'"; });
    requireValue(right, *node.children[1], node.position,
                 [&] { return "the right operand of '" + std::string(op) + "'"; });

    if (left.isNumber() && right.isNumber()) {
      const double l = left.realValue();
      const double r = right.realValue();
      switch (node.op) {
        case Op::Add: return Any(l + r);
        case Op::Subtract: return Any(l - r);
        case Op::Multiply: return Any(l * r);
        case Op::Divide: return Any(l / r);
        case Op::BitAnd:
        case Op::BitOr:
        case Op::BitXor: {
          const std::int64_t li = integerOperand(left, node, "left");
          const std::int64_t ri = integerOperand(right, node, "right");
          const std::int64_t result = node.op == Op::BitAnd ? (li & ri) : node.op == Op::BitOr ? (li | ri) : (li ^ ri);
          return Any(static_cast<double>(result));
        }
        case Op::And:
        case Op::Or: {
          const bool lb = boolOperand(left, node, "left");
          const bool rb = boolOperand(right, node, "right");
          return Any(node.op == Op::And ? (lb && rb) : (lb || rb));
        }
        case Op::Concat: break;  // needs a string: below
        default: fail(node.position, "internal error: unknown binary operator");
      }
    }
    if (left.isString() && right.isString() && (node.op == Op::Add || node.op == Op::Concat))
      return checkedString(left.stringValue() + right.stringValue(), node.position);
    if (node.op == Op::Concat && (left.isString() || left.isNumber()) && (right.isString() || right.isNumber()) &&
        (left.isString() || right.isString())) {
      return checkedString((left.isString() ? left.stringValue() : numberText(left)) +
                               (right.isString() ? right.stringValue() : numberText(right)),
                           node.position);
    }
    if (node.op == Op::Concat)
      fail(node.position, "'..' needs a string on at least one side and numbers or strings on both; got " +
                              describe(left) + " and " + describe(right));
    fail(node.position, "'" + std::string(op) + "' cannot combine " + describe(left) + " and " + describe(right) +
                            (node.op == Op::Add && (left.isString() || right.isString())
                                 ? " (use '..' to join text and numbers)"
                                 : ""));
  }

  /// A string read as a number for comparing or storing: 'true', 'false', enum names and
  /// numeric text.
  Expected<Any> stringAsNumber(const std::string& text) const {
    if (text == "true") return Any(true);
    if (text == "false") return Any(false);
    if (env_.enums) {
      if (auto it = env_.enums->find(text); it != env_.enums->end()) return Any(it->second);
    }
    try {
      if (isIntegerLiteral(text)) return Any(convertFromString<std::int64_t>(text));
      return Any(convertFromString<double>(text));
    } catch (const std::exception&) {
      return unexpected("'" + text + "' is not a number");
    }
  }

  static bool compareNumbers(const Any& l, const Any& r, Op op) {
    if (l.isIntegral() && r.isIntegral()) {
      const std::int64_t a = l.integerValue();
      const std::int64_t b = r.integerValue();
      switch (op) {
        case Op::Equal: return a == b;
        case Op::NotEqual: return a != b;
        case Op::Less: return a < b;
        case Op::LessEqual: return a <= b;
        case Op::Greater: return a > b;
        case Op::GreaterEqual: return a >= b;
        default: return false;
      }
    }
    const double a = l.realValue();
    const double b = r.realValue();
    // BT.CPP's equality of reals: within the float epsilon, so that 0.1 + 0.2 == 0.3.
    const bool same = std::abs(a - b) <= static_cast<double>(std::numeric_limits<float>::epsilon());
    switch (op) {
      case Op::Equal: return same;
      case Op::NotEqual: return !same;
      case Op::Less: return a < b;
      case Op::LessEqual: return a <= b;
      case Op::Greater: return a > b;
      case Op::GreaterEqual: return a >= b;
      default: return false;
    }
  }

  static bool compareStrings(const std::string& a, const std::string& b, Op op) {
    const int order = a.compare(b);
    switch (op) {
      case Op::Equal: return order == 0;
      case Op::NotEqual: return order != 0;
      case Op::Less: return order < 0;
      case Op::LessEqual: return order <= 0;
      case Op::Greater: return order > 0;
      case Op::GreaterEqual: return order >= 0;
      default: return false;
    }
  }

  bool compare(const Any& left, const Any& right, Op op, std::size_t position) {
    if (left.isNumber() && right.isNumber()) return compareNumbers(left, right, op);
    if (left.isString() && right.isString()) {
      // Two numbers given as text (say, literals from SubTree ports) compare as numbers.
      auto l = numberInText(left.stringValue());
      auto r = l ? numberInText(right.stringValue()) : std::nullopt;
      if (l && r) return compareNumbers(*l, *r, op);
      return compareStrings(left.stringValue(), right.stringValue(), op);
    }
    if ((left.isString() && right.isNumber()) || (left.isNumber() && right.isString())) {
      const Any& text = left.isString() ? left : right;
      auto number = stringAsNumber(text.stringValue());
      if (!number)
        fail(position, std::string("cannot compare ") + describe(left) + " with " + describe(right) + ": " +
                           number.error());
      return left.isString() ? compareNumbers(number.value(), right, op) : compareNumbers(left, number.value(), op);
    }
    fail(position, std::string("cannot compare ") + describe(left) + " with " + describe(right));
  }

  Any comparison(const Node& node) {
    Any left = eval(*node.children[0]);
    for (std::size_t i = 0; i < node.comparisons.size(); ++i) {
      const auto [op, position] = node.comparisons[i];
      Any right = eval(*node.children[i + 1]);
      requireValue(left, *node.children[i], position,
                   [op = op] { return std::string("the left operand of '") + spell(op) + "'"; });
      requireValue(right, *node.children[i + 1], position,
                   [op = op] { return std::string("the right operand of '") + spell(op) + "'"; });
      if (!compare(left, right, op, position)) return Any(false);  // the rest is not evaluated
      left = std::move(right);
    }
    return Any(true);
  }

  Any ternary(const Node& node) {
    const Node& condition_node = *node.children[0];
    const Any condition = eval(condition_node);
    requireValue(condition, condition_node, node.position, [] { return std::string("the condition of '?'"); });
    bool truth = false;
    if (condition.isString()) truth = !condition.stringValue().empty();
    else if (condition.isNumber()) truth = condition.realValue() != 0.0;
    else fail(node.position, "the condition of '?' must be a number, a bool or a string, not " + describe(condition));
    return eval(*node.children[truth ? 1 : 2]);
  }

  // ---- assignments --------------------------------------------------------------------

  Any assignment(const Node& node) {
    const std::string& key = node.name;
    Blackboard& board = blackboard(node.name_position, key);
    auto entry = board.getEntry(key);
    if (!entry && node.op != Op::Create) {
      fail(node.name_position, "variable '" + key + "' does not exist" +
                                   (node.op == Op::Assign ? " (use ':=' to create it)" : ""));
    }
    const Node& source = *node.children[0];
    Any value = eval(source);
    requireValue(value, source, node.position,
                 [&] { return std::string("the right side of '") + spell(node.op) + "'"; });

    if (node.op != Op::Create && node.op != Op::Assign) {
      Any current;
      {
        std::lock_guard<std::mutex> lock(entry->mutex);
        current = entry->value;
      }
      if (current.empty()) fail(node.name_position, "variable '" + key + "' has no value yet");
      value = compound(node, current, value);
    }
    store(node, entry, std::move(value));
    return board.getAny(key);
  }

  /// The new value of `x op= value`, before it is converted to the type of x.
  Any compound(const Node& node, const Any& current_value, const Any& given) {
    const std::string op = spell(node.op);
    const bool joins = node.op == Op::AddAssign && current_value.isString() && given.isString();
    const Any current = joins ? current_value : arithmeticOperand(current_value, node.position);
    const Any value = joins ? given : arithmeticOperand(given, node.position);
    // An entry holding numeric text keeps holding text, now of the computed number.
    if (current_value.isString() && current.isNumber() && value.isNumber())
      return Any(numberAsEntryText(numericCompound(node, current, value)));
    if (value.isNumber()) return numericCompound(node, current, value);
    if (value.isString()) {
      if (node.op != Op::AddAssign) fail(node.position, "'" + op + "' cannot be used with a string (only '+=' can)");
      if (!current.isString())
        fail(node.position, "'+=' with a string needs a string in '" + node.name + "', which holds " +
                                kindName(current));
      return checkedString(current.stringValue() + value.stringValue(), node.position);
    }
    fail(node.position, "'" + op + "' cannot be used with " + describe(value));
  }

  /// `current op value` for two numbers.
  Any numericCompound(const Node& node, const Any& current, const Any& value) {
    if (!current.isNumber())
      fail(node.position, "'" + std::string(spell(node.op)) + "' needs a number in '" + node.name + "', which holds " +
                              kindName(current));
    // Integers stay exact where BT.CPP's double arithmetic would round (beyond 2^53).
    if (current.isIntegral() && value.isIntegral() && node.op != Op::DivideAssign) {
      std::int64_t result = 0;
      const std::int64_t a = current.integerValue();
      const std::int64_t b = value.integerValue();
      const bool overflow = node.op == Op::AddAssign        ? __builtin_add_overflow(a, b, &result)
                            : node.op == Op::SubtractAssign ? __builtin_sub_overflow(a, b, &result)
                                                            : __builtin_mul_overflow(a, b, &result);
      if (!overflow) return Any(result);
    }
    const double a = current.realValue();
    const double b = value.realValue();
    switch (node.op) {
      case Op::AddAssign: return Any(a + b);
      case Op::SubtractAssign: return Any(a - b);
      case Op::MultiplyAssign: return Any(a * b);
      case Op::DivideAssign: return Any(a / b);
      default: break;
    }
    fail(node.position, "internal error: unknown assignment");
  }

  /// Writes `value` to the variable of `node`; `entry` is null if it does not exist yet.
  void store(const Node& node, const std::shared_ptr<Blackboard::Entry>& entry, Any value) {
    Blackboard& board = *env_.blackboard;
    const std::string& key = node.name;
    bool strongly_typed = false;
    bool string_typed = false;
    Any current;
    if (entry) {
      std::lock_guard<std::mutex> lock(entry->mutex);
      strongly_typed = entry->info.isStronglyTyped();
      string_typed = entry->info.type() == typeid(std::string);
      current = entry->value;
    }
    // A new entry, or an untyped one without a value: the value fixes the type.
    // An entry declared by a port: the blackboard converts (or refuses) as for any writer.
    if (entry && !strongly_typed && !current.empty()) value = conformToCurrent(node, current, std::move(value));
    // BT.CPP stores a number as is into a string port's entry that has no value yet (e.g.
    // Switch's 'variable'), and its readers then see the number as text. Storing that text
    // gives them the same string and keeps the entry's declared type.
    if (string_typed && current.empty() && value.isNumber()) value = Any(numberText(value));
    try {
      board.setAny(key, std::move(value), TypeInfo());
    } catch (const std::exception& e) {
      fail(node.position, "cannot assign to '" + key + "': " + e.what());
    }
  }

  /// `value` converted to the type `current` has, as BT.CPP keeps the type of an entry
  /// once it holds a value (even an entry created without a declared type).
  Any conformToCurrent(const Node& node, const Any& current, Any value) {
    const std::string& key = node.name;
    auto refuse = [&](const std::string& why) {
      fail(node.position, "cannot assign " + describe(value) + " to '" + key + "', which holds " + kindName(current) +
                              (why.empty() ? "" : ": " + why));
    };
    if (current.isString()) {
      if (!value.isString()) refuse("");
      return value;
    }
    if (current.isNumber()) {
      Any number = value;
      if (value.isString()) {
        auto parsed = stringAsNumber(value.stringValue());
        if (!parsed) refuse(parsed.error());
        number = parsed.value();
      } else if (!value.isNumber()) {
        refuse("");
      }
      auto converted = numberAs(current.type(), number, current.isIntegral());
      if (!converted) refuse(converted.error());
      return converted.value();
    }
    if (value.type() != current.type()) refuse("");
    return value;
  }

  const Program& program_;
  ScriptEnvironment& env_;
};

}  // namespace

Any evaluate(const Program& program, ScriptEnvironment& env) { return Evaluator(program, env).run(); }

}  // namespace servotree::bt::script
