#pragma once
// Errors as values for bad input (Jolt's Result): a function that validates what a user gave it
// returns Result<T>; asserts are kept for broken invariants inside the library.

#include <cassert>
#include <cstdio>
#include <string>
#include <utility>
#include <variant>

namespace defvol {

/// What went wrong with an input, worded for the person who supplied it: what, where, how to fix.
struct Error {
  std::string message;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    assert(ok());
    return std::get<T>(data_);
  }
  T& value() & {
    assert(ok());
    return std::get<T>(data_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(data_));
  }
  const Error& error() const {
    assert(!ok());
    return std::get<Error>(data_);
  }

 private:
  std::variant<T, Error> data_;
};

/// A number as a person would write it in a message ("%g": 1e-300, not 0.000000).
inline std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// For validations that produce no value.
struct Ok {};
using Status = Result<Ok>;

}  // namespace defvol
