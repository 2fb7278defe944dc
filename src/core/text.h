#pragma once
// Text at the edge: what tandem reads from users (YAML strings, arguments, file names) is checked as UTF-8 before
// it reaches a message or a JSON record, and the JSON writers never fail on text that slipped through.
#include <cstddef>
#include <string>
#include <string_view>

namespace tandem {

/// The offset of the first byte of `s` that is not well-formed UTF-8 (RFC 3629: no overlong forms, no encoded
/// surrogates, nothing above U+10FFFF, no truncated sequence), or std::string_view::npos when all of `s` is.
std::size_t invalid_utf8_at(std::string_view s);
/// Whether all of `s` is well-formed UTF-8.
inline bool is_utf8(std::string_view s) { return invalid_utf8_at(s) == std::string_view::npos; }
/// `s` with every byte that is not part of well-formed UTF-8 written as \xNN (the rest unchanged), for messages.
std::string printable(std::string_view s);
/// "must be UTF-8 text, got byte 0xE9 at offset 4 in 'caf\xE9'" for a string `s` that is not (where is_utf8 fails).
std::string utf8_problem(std::string_view s);
/// What makes `s` unfit as a name or a line of text read from a user ("" when nothing does): not UTF-8
/// (utf8_problem), or a control character other than tab, line feed and carriage return (a NUL would cut the
/// text short in every C string it reaches), e.g. "must not hold control characters, got U+0000 at offset 3".
std::string text_problem(std::string_view s);

/// `j` (an nlohmann::json or ordered_json) as JSON text, indented by `indent` (-1: one line). Text that is not
/// UTF-8 is written with U+FFFD in place of each bad byte rather than throwing.
template <class Json>
std::string json_text(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace tandem
