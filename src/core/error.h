#pragma once
// Error conventions of tandem.
//  * UserError: bad user input (config, scenario, checkpoint, CLI flag). The CLI prints it and exits with 2.
//  * TANDEM_CHECK: a programmer's bug (a broken invariant). It aborts with the message and the location.
#include <source_location>
#include <stdexcept>
#include <string>

namespace tandem {

/// Bad input from a user: a message that names the file, the line, the key and the bad value.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caller's location: std::source_location where the standard library has it, else the same from the
/// compiler's builtins (clang 14 over libstdc++ 12, the fuzzers' and sanitizers' compiler, lacks it).
#if defined(__cpp_lib_source_location)
using SourceLocation = std::source_location;
#else
struct SourceLocation {
  static constexpr SourceLocation current(const char* file = __builtin_FILE(), unsigned line = __builtin_LINE(),
                                          const char* function = __builtin_FUNCTION()) noexcept {
    return {file, line, function};
  }
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr unsigned line() const noexcept { return line_; }
  constexpr const char* function_name() const noexcept { return function_; }
  const char* file_;
  unsigned line_;
  const char* function_;
};
#endif

/// Prints `message` with the source location and aborts. For broken invariants only, never for user input.
[[noreturn]] void panic(const std::string& message, SourceLocation where = SourceLocation::current());

}  // namespace tandem

/// Aborts with a message when an internal invariant does not hold.
#define TANDEM_CHECK(cond, message)                                                     \
  do {                                                                                  \
    if (!(cond)) ::tandem::panic(std::string("check failed: " #cond ": ") + (message)); \
  } while (0)
