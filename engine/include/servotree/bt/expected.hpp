// A value or the reason there is none; how expected failures (a port without a value, a
// string that is not a number) are returned without exceptions.
#pragma once

#include <string>
#include <utility>
#include <variant>

#include "servotree/bt/errors.hpp"

namespace servotree::bt {

/// The error half of Expected; construct with unexpected("why").
struct Unexpected {
  std::string error;
};
inline Unexpected unexpected(std::string error) { return Unexpected{std::move(error)}; }

/// Holds a T or an error message. value() on an error throws RuntimeError with the message.
template <typename T>
class Expected {
 public:
  Expected(T value) : state_(std::in_place_index<0>, std::move(value)) {}
  Expected(Unexpected error) : state_(std::in_place_index<1>, std::move(error.error)) {}

  bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  const T& value() const& {
    if (!has_value()) throw RuntimeError(error());
    return std::get<0>(state_);
  }
  T&& value() && {
    if (!has_value()) throw RuntimeError(error());
    return std::get<0>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  template <typename U>
  T value_or(U&& fallback) const {
    return has_value() ? std::get<0>(state_) : static_cast<T>(std::forward<U>(fallback));
  }
  const std::string& error() const {
    static const std::string none;
    return has_value() ? none : std::get<1>(state_);
  }

 private:
  std::variant<T, std::string> state_;
};

/// Success or an error message, for operations that return nothing.
class Result {
 public:
  Result() = default;
  Result(Unexpected error) : error_(std::move(error.error)), ok_(false) {}
  bool has_value() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& error() const { return error_; }

 private:
  std::string error_;
  bool ok_ = true;
};

}  // namespace servotree::bt
