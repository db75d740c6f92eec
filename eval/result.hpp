// SPDX-License-Identifier: MIT
// The value of a metric, or the reason it could not be computed. Every eval/ function returns one:
// bad input (empty window, mismatched lengths, NaN samples, ...) gives an error message, never a
// crash and never a silently wrong number.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace landloc::eval {

template <class T>
class Result {
 public:
  static Result success(T value) {
    Result r;
    r.value_ = std::move(value);
    return r;
  }
  static Result failure(std::string message) {
    Result r;
    r.error_ = message.empty() ? std::string("unspecified error") : std::move(message);
    return r;
  }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  // Throws std::bad_optional_access on a failed result.
  const T& value() const { return value_.value(); }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  // Empty on success.
  const std::string& error() const { return error_; }

 private:
  Result() = default;
  std::optional<T> value_;
  std::string error_;
};

}  // namespace landloc::eval
