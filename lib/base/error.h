// Errors in three tiers (STYLE.md):
//  - programmer error: VALVEMAP_CHECK aborts with file and line, always on;
//  - bad data or configuration: a returned Error inside Expected<T>, message with
//    file:line:column and what was expected; apps map Error::Kind to an exit code
//    (apps/common/cli.h);
//  - numerical outcome: data (base/summary.h, a termination reason), not an Error.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <expected>
#include <string>
#include <utility>

namespace valvemap {

struct Error {
  // kUsage: bad arguments or options; kBadInput: bad input data; kCheckFailed: the job ran but
  // its result failed a check the caller asked for (e.g. a document that would hold a NaN).
  enum class Kind { kUsage, kBadInput, kCheckFailed };
  Kind kind = Kind::kBadInput;
  std::string message;
};

template <typename T>
using Expected = std::expected<T, Error>;

// Bad input with no location (e.g. a file that cannot be opened).
inline std::unexpected<Error> BadInput(std::string message) {
  return std::unexpected(Error{Error::Kind::kBadInput, std::move(message)});
}

// Bad input at a place in a text file: "file:line:column: message" (1-based line and column).
inline std::unexpected<Error> BadInputAt(const std::string& file, long line, long column, const std::string& message) {
  return BadInput(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message);
}

inline std::unexpected<Error> UsageError(std::string message) {
  return std::unexpected(Error{Error::Kind::kUsage, std::move(message)});
}

inline std::unexpected<Error> CheckFailed(std::string message) {
  return std::unexpected(Error{Error::Kind::kCheckFailed, std::move(message)});
}

[[noreturn]] inline void CheckFailure(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: internal check failed: %s\n", file, line, condition);
  std::abort();
}

}  // namespace valvemap

// Always-on assertion for programmer errors (never for bad data).
#define VALVEMAP_CHECK(condition) ((condition) ? (void)0 : ::valvemap::CheckFailure(#condition, __FILE__, __LINE__))
