#include "core/text.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace tandem {
namespace {

TEST(Utf8, WellFormedTextPasses) {
  EXPECT_TRUE(is_utf8(""));
  EXPECT_TRUE(is_utf8("boxes_L1.5"));
  EXPECT_TRUE(is_utf8("mean ± std, Δa, 車, \xF0\x9F\x98\x80"));  // 2-, 3- and 4-byte sequences
  EXPECT_TRUE(
      is_utf8("\xEF\xBB\xBF"
              "a: 1"));                          // a BOM is a character
  EXPECT_TRUE(is_utf8("\xF4\x8F\xBF\xBF"));      // U+10FFFF
  EXPECT_TRUE(is_utf8(std::string("a\0b", 3)));  // NUL is U+0000
}

TEST(Utf8, MalformedTextIsLocated) {
  EXPECT_EQ(invalid_utf8_at("caf\xE9\xFF"), 3u);  // Latin-1 bytes
  EXPECT_EQ(invalid_utf8_at("\xFF"), 0u);
  EXPECT_EQ(invalid_utf8_at("ab\xC0\xAF"), 2u);            // overlong '/'
  EXPECT_EQ(invalid_utf8_at("\xE0\x80\xAF"), 0u);          // overlong 3-byte
  EXPECT_EQ(invalid_utf8_at("\xF0\x80\x80\xAF"), 0u);      // overlong 4-byte
  EXPECT_EQ(invalid_utf8_at("x\xED\xA0\x80"), 1u);         // an encoded surrogate U+D800
  EXPECT_EQ(invalid_utf8_at("\xF4\x90\x80\x80"), 0u);      // above U+10FFFF
  EXPECT_EQ(invalid_utf8_at("ok\xE2\x82"), 2u);            // truncated at the end
  EXPECT_EQ(invalid_utf8_at("\x80"), 0u);                  // a lone continuation byte
  EXPECT_EQ(invalid_utf8_at("\xF8\x88\x80\x80\x80"), 0u);  // 5-byte forms are gone
}

TEST(Utf8, PrintableEscapesOnlyTheBadBytes) {
  EXPECT_EQ(printable("caf\xE9\xFF ±"), "caf\\xE9\\xFF ±");
  EXPECT_EQ(printable("plain\nlines"), "plain\nlines");
  EXPECT_EQ(utf8_problem("caf\xE9"), "must be UTF-8 text, got byte 0xE9 at offset 3 in 'caf\\xE9'");
  EXPECT_EQ(utf8_problem("café"), "");
}

TEST(Utf8, TextProblemAlsoRefusesControlCharacters) {
  EXPECT_EQ(text_problem("tab\tand\nlines\r\n ± ok"), "");
  EXPECT_EQ(text_problem(std::string("nul\0x", 5)),
            "must not hold control characters, got U+0000 at offset 3 in 'nul\\x00x'");
  EXPECT_NE(text_problem("bell\a").find("U+0007 at offset 4"), std::string::npos);
  EXPECT_NE(text_problem("del\x7f").find("U+007F"), std::string::npos);
  EXPECT_EQ(text_problem("caf\xE9"), utf8_problem("caf\xE9"));
}

TEST(JsonText, BadTextIsReplacedNotThrown) {
  const nlohmann::json j = {{"name", "caf\xE9\xFF"}, {"n", 1}};
  EXPECT_THROW(j.dump(), nlohmann::json::type_error);  // nlohmann's default: type_error.316
  EXPECT_EQ(json_text(j), "{\"n\":1,\"name\":\"caf\xEF\xBF\xBD\xEF\xBF\xBD\"}");
  EXPECT_EQ(json_text(nlohmann::ordered_json{{"b", "x"}, {"a", 2}}, 1), "{\n \"b\": \"x\",\n \"a\": 2\n}");
}

}  // namespace
}  // namespace tandem
