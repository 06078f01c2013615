#pragma once
/// \file
/// Error values returned across the sim boundary (docs/architecture.md section 3). No exception
/// leaves sim.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <variant>

namespace fish::sim {

/// A user-facing error: one sentence saying what is wrong and, where there is one, the fix.
struct Error {
  std::string message;  ///< Human-readable, no trailing newline.
};

/// Either a value or an Error (a small std::expected stand-in; C++20 has none).
template <typename T>
class Result {
 public:
  /// Success.
  Result(T value) : data_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  /// Failure.
  Result(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  /// True when a value is held.
  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }
  /// The value; only valid when ok().
  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  /// The error; only valid when !ok().
  const Error& error() const { return std::get<Error>(data_); }

 private:
  std::variant<T, Error> data_;
};

}  // namespace fish::sim

/// Broken-invariant check (a bug, not bad input). On in Debug and RelWithDebInfo.
#ifdef FISH_ENABLE_ASSERTS
#define FISH_ASSERT(cond)                                                                 \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "%s:%d: FISH_ASSERT failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (false)
#else
#define FISH_ASSERT(cond) \
  do {                    \
  } while (false)
#endif
