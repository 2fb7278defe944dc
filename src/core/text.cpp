#include "core/text.h"

#include <fmt/format.h>

namespace tandem {
namespace {

/// The length of the well-formed UTF-8 sequence at the start of `s` (not empty), or 0 when there is none.
std::size_t sequence_length(std::string_view s) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  // The lead byte fixes the length and the range of the second byte (RFC 3629, table 3-7 of Unicode 15).
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c == 0xE0) {
    n = 3, lo = 0xA0;  // no overlong 3-byte form
  } else if (c >= 0xE1 && c <= 0xEC) {
    n = 3;
  } else if (c == 0xED) {
    n = 3, hi = 0x9F;  // no UTF-16 surrogates U+D800..U+DFFF
  } else if (c >= 0xEE && c <= 0xEF) {
    n = 3;
  } else if (c == 0xF0) {
    n = 4, lo = 0x90;  // no overlong 4-byte form
  } else if (c >= 0xF1 && c <= 0xF3) {
    n = 4;
  } else if (c == 0xF4) {
    n = 4, hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;  // a continuation byte, an overlong 2-byte lead (C0, C1) or F5..FF
  }
  if (s.size() < n || b(1) < lo || b(1) > hi) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if (b(i) < 0x80 || b(i) > 0xBF) return 0;
  return n;
}

}  // namespace

std::size_t invalid_utf8_at(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequence_length(s.substr(i));
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::string printable(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequence_length(s.substr(i));
    if (n == 0) {
      out += fmt::format("\\x{:02X}", static_cast<unsigned char>(s[i]));
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string utf8_problem(std::string_view s) {
  const std::size_t at = invalid_utf8_at(s);
  if (at == std::string_view::npos) return "";
  return fmt::format("must be UTF-8 text, got byte 0x{:02X} at offset {} in '{}'", static_cast<unsigned char>(s[at]),
                     at, printable(s));
}

std::string text_problem(std::string_view s) {
  if (std::string problem = utf8_problem(s); !problem.empty()) return problem;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F)
      return fmt::format("must not hold control characters, got U+{:04X} at offset {} in '{}'", c, i,
                         printable(s.substr(0, i)) + fmt::format("\\x{:02X}", c) + printable(s.substr(i + 1)));
  }
  return "";
}

}  // namespace tandem
