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

/// Prints `message` with the source location and aborts. For broken invariants only, never for user input.
[[noreturn]] void panic(const std::string& message,
                        std::source_location where = std::source_location::current());

}  // namespace tandem

/// Aborts with a message when an internal invariant does not hold.
#define TANDEM_CHECK(cond, message)                                                   \
  do {                                                                                \
    if (!(cond)) ::tandem::panic(std::string("check failed: " #cond ": ") + (message)); \
  } while (0)
