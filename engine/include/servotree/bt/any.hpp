// Any: the value type of the blackboard and of the script language.
// Numbers are kept as int64 or double (remembering the type they were written as) so that
// reading them back as another arithmetic type is a checked conversion, as in BehaviorTree.CPP:
// an int 300 does not read as uint8_t, a double 2.5 does not read as int, 2.0 does.
#pragma once

#include <any>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <typeindex>

#include "servotree/bt/convert.hpp"
#include "servotree/bt/expected.hpp"

namespace servotree::bt {

class Any {
 public:
  /// How the value is stored: what the script language and JSON printing look at.
  enum class Kind : std::uint8_t { Empty, Integer, Real, String, Other };

  Any() = default;
  Any(const char* text) : kind_(Kind::String), text_(text), type_(typeid(std::string)) {}
  Any(std::string text) : kind_(Kind::String), text_(std::move(text)), type_(typeid(std::string)) {}
  Any(std::string_view text) : Any(std::string(text)) {}
  template <typename T, typename = std::enable_if_t<!std::is_same_v<std::decay_t<T>, Any> &&
                                                    !std::is_convertible_v<T, std::string_view>>>
  Any(const T& value) : type_(typeid(T)) {
    if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
      kind_ = Kind::Integer;
      integer_ = static_cast<std::int64_t>(value);
    } else if constexpr (std::is_floating_point_v<T>) {
      kind_ = Kind::Real;
      real_ = static_cast<double>(value);
    } else {
      kind_ = Kind::Other;
      other_ = value;
    }
  }

  Kind kind() const { return kind_; }
  bool empty() const { return kind_ == Kind::Empty; }
  bool isNumber() const { return kind_ == Kind::Integer || kind_ == Kind::Real; }
  bool isIntegral() const { return kind_ == Kind::Integer; }
  bool isString() const { return kind_ == Kind::String; }
  /// The type the value was written as (bool, an enum, float, ...).
  std::type_index type() const { return type_; }
  std::string typeName() const { return empty() ? "empty" : demangle(type_); }

  /// Read the value as a T, converting numbers with range checks and strings through
  /// convertFromString<T>. The error says what could not become what.
  template <typename T>
  Expected<T> tryCast() const;

  /// As tryCast, but throws RuntimeError.
  template <typename T>
  T cast() const {
    return tryCast<T>().value();
  }

  /// The stored value if it is exactly a T (no conversion), else nullptr. Not for numbers/strings.
  template <typename T>
  const T* castPtr() const {
    return kind_ == Kind::Other ? std::any_cast<T>(&other_) : nullptr;
  }

  /// Raw access for the script language and printers.
  std::int64_t integerValue() const { return integer_; }
  double realValue() const { return kind_ == Kind::Real ? real_ : static_cast<double>(integer_); }
  const std::string& stringValue() const { return text_; }
  bool isBool() const { return type_ == typeid(bool); }

 private:
  template <typename T>
  Expected<T> numberAs() const;

  Kind kind_ = Kind::Empty;
  std::int64_t integer_ = 0;
  double real_ = 0.0;
  std::string text_;
  std::any other_;
  std::type_index type_ = typeid(void);
};

template <typename T>
Expected<T> Any::numberAs() const {
  const std::string what = "cannot read " + typeName() + " value ";
  if constexpr (std::is_same_v<T, bool>) {
    const double v = realValue();
    if (v == 0.0) return false;
    if (v == 1.0) return true;
    return unexpected(what + formatReal(v) + " as bool (only 0 and 1 are)");
  } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
    using Limits = std::numeric_limits<std::conditional_t<std::is_enum_v<T>, std::int64_t, T>>;
    if (kind_ == Kind::Real) {
      if (!std::isfinite(real_) || std::floor(real_) != real_)
        return unexpected(what + formatReal(real_) + " as " + demangle(typeid(T)) +
                          ": not a whole number");
      // max() rounds up when converted to double; 2^digits is the exact exclusive bound.
      if (real_ < static_cast<double>(Limits::lowest()) || real_ >= std::ldexp(1.0, Limits::digits))
        return unexpected(what + formatReal(real_) + " as " + demangle(typeid(T)) + ": out of range");
      if constexpr (std::is_enum_v<T>) return static_cast<T>(static_cast<std::int64_t>(real_));
      else return static_cast<T>(real_);
    }
    if constexpr (std::is_enum_v<T>) {
      return static_cast<T>(integer_);
    } else {
      const bool fits = std::is_signed_v<T>
                            ? (integer_ >= static_cast<std::int64_t>(Limits::lowest()) &&
                               (sizeof(T) >= 8 || integer_ <= static_cast<std::int64_t>(Limits::max())))
                            : (integer_ >= 0 && (sizeof(T) >= 8 ||
                                                 static_cast<std::uint64_t>(integer_) <= static_cast<std::uint64_t>(Limits::max())));
      if (!fits)
        return unexpected(what + std::to_string(integer_) + " as " + demangle(typeid(T)) + ": out of range");
      return static_cast<T>(integer_);
    }
  } else {
    return static_cast<T>(realValue());
  }
}

template <typename T>
Expected<T> Any::tryCast() const {
  if constexpr (std::is_same_v<T, Any>) {
    return *this;
  } else {
    switch (kind_) {
      case Kind::Empty:
        return unexpected("the value is empty");
      case Kind::Integer:
      case Kind::Real:
        if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
          return numberAs<T>();
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (isBool()) return std::string(integer_ ? "true" : "false");
          if (kind_ == Kind::Integer) return std::to_string(integer_);
          return formatReal(real_);
        } else {
          return unexpected("cannot read the number stored as " + typeName() + " as " +
                            demangle(typeid(T)));
        }
      case Kind::String:
        if constexpr (std::is_same_v<T, std::string>) {
          return text_;
        } else {
          try {
            return convertFromString<T>(text_);
          } catch (const std::exception& e) {
            return unexpected(e.what());
          }
        }
      case Kind::Other:
        if (const T* value = std::any_cast<T>(&other_)) return *value;
        return unexpected("cannot read a value of type " + typeName() + " as " + demangle(typeid(T)));
    }
    return unexpected("corrupt value");
  }
}

}  // namespace servotree::bt
