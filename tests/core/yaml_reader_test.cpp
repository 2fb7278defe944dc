#include "core/yaml_reader.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace tandem {
namespace {

/// Parses `text` as "t.yaml", runs `read` on it and expects a UserError whose message holds every one of `parts`.
void expect_error(const std::string& text, const std::function<void(const YamlMap&)>& read,
                  const std::vector<std::string>& parts) {
  try {
    const YamlMap m = YamlMap::from_string(text, "t.yaml");
    read(m);
    ADD_FAILURE() << "no UserError for:\n" << text;
  } catch (const UserError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

/// The message of the UserError `read` throws on `text` ("" and a test failure when none is thrown).
std::string error_of(const std::string& text, const std::function<void(const YamlMap&)>& read) {
  try {
    read(YamlMap::from_string(text, "t.yaml"));
  } catch (const UserError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UserError for:\n" << text;
  return "";
}

/// Wide enough for any value these tests read; the project's readers give each key its physical range.
const Bound kAny = Bound::closed(-1e300, 1e300);

// ---- Bound ------------------------------------------------------------------------------------------------

TEST(Bound, DescribeWording) {
  EXPECT_EQ(Bound::closed(0.0, 1.0).describe(), "must be in [0, 1]");
  EXPECT_EQ(Bound::closed(0.01, 0.6).describe(), "must be in [0.01, 0.6]");
  EXPECT_EQ(Bound::left_open(0.0, 0.05).describe(), "must be in (0, 0.05]");
  EXPECT_EQ((Bound{-1.0, 1.0, false, true}).describe(), "must be in [-1, 1)");
}

TEST(Bound, Admits) {
  EXPECT_FALSE(Bound::left_open(0.0, 1.0).admits(0.0));
  EXPECT_TRUE(Bound::left_open(0.0, 1.0).admits(1e-12));
  EXPECT_TRUE(Bound::closed(0.0, 1.0).admits(0.0));
  EXPECT_TRUE(Bound::closed(0.0, 1.0).admits(1.0));
  EXPECT_FALSE(Bound::closed(0.0, 1.0).admits(1.0000001));
  EXPECT_FALSE(Bound::closed(0.0, 1.0).admits(-1e-12));
  EXPECT_FALSE((Bound{0.0, 1.0, true, true}).admits(1.0));
  EXPECT_FALSE((Bound{0.0, 1.0, true, true}).admits(0.0));
  EXPECT_TRUE((Bound{0.0, 1.0, true, true}).admits(0.5));
  EXPECT_TRUE(kAny.admits(-1e300));
  EXPECT_FALSE(kAny.admits(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(kAny.admits(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(kAny.admits(-std::numeric_limits<double>::infinity()));
}

TEST(BoundDeathTest, ReadingWithoutAFiniteRangeIsABug) {
  const YamlMap m = YamlMap::from_string("a: 1\n", "t.yaml");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DEATH(m.number("a", Bound::closed(0.0, inf)), "a is read without a finite physical range");
  EXPECT_DEATH(m.number("a", Bound::closed(2.0, 1.0)), "a is read without a finite physical range");
}

TEST(YamlMap, ListLengthsAreBounded) {
  expect_error("w: [[1, 2], [3, 4], [5, 6]]\n", [](const YamlMap& m) { m.number_rows("w", 2, 2, kAny); },
               {"t.yaml:1:", "w must have at most 2 rows, got 3"});
  expect_error("o: [{a: 1}, {a: 2}]\n", [](const YamlMap& m) { m.maps("o", 1); },
               {"t.yaml:1:", "o must have at most 1 entries, got 2"});
  expect_error("w: [[1, 2], [3, 400]]\n",
               [](const YamlMap& m) { m.number_rows("w", 2, 10, Bound::closed(0.0, 100.0)); },
               {"w[1][1] must be in [0, 100], got 400"});
}

// ---- reading valid values ---------------------------------------------------------------------------------

TEST(YamlMap, Numbers) {
  const YamlMap m = YamlMap::from_string("a: 2.5\nb: -3\nc: 1e-3\nd: 0\n", "t.yaml");
  EXPECT_DOUBLE_EQ(m.number("a", kAny), 2.5);
  EXPECT_DOUBLE_EQ(m.number("b", kAny), -3.0);
  EXPECT_DOUBLE_EQ(m.number("c", Bound::left_open(0.0, 1e300)), 1e-3);
  EXPECT_DOUBLE_EQ(m.number("d", Bound::closed(0.0, 1e300)), 0.0);
  EXPECT_NO_THROW(m.finish());
}

TEST(YamlMap, Integers) {
  const YamlMap m = YamlMap::from_string("n: 50\nneg: -7\nbig: 2147483647\nsmall: -2147483648\n", "t.yaml");
  EXPECT_EQ(m.integer("n", Bound::closed(1, 1e300)), 50);
  EXPECT_EQ(m.integer("neg", kAny), -7);
  EXPECT_EQ(m.integer("big", kAny), std::numeric_limits<int>::max());
  EXPECT_EQ(m.integer("small", kAny), std::numeric_limits<int>::min());
  EXPECT_NO_THROW(m.finish());
}

TEST(YamlMap, IntegerRejectsFractionsAndOverflow) {
  expect_error("a: 1\nn: 2.5\n", [](const YamlMap& m) { m.integer("n", kAny); },
               {"t.yaml:2:", "n must be an integer", "'2.5'"});
  expect_error("n: abc\n", [](const YamlMap& m) { m.integer("n", kAny); },
               {"t.yaml:1:", "n must be an integer", "'abc'"});
  expect_error("n: [1]\n", [](const YamlMap& m) { m.integer("n", kAny); },
               {"t.yaml:1:", "n must be an integer", "a list"});
  expect_error("n: 0\n", [](const YamlMap& m) { m.integer("n", Bound::closed(1, 1e300)); },
               {"t.yaml:1:", "n must be in [1, 1e+300], got 0"});
  // Out of int range: the message must say so, not pretend the value is not finite.
  const std::string msg = error_of("n: 99999999999\n", [](const YamlMap& m) { m.integer("n", kAny); });
  EXPECT_NE(msg.find("t.yaml:1: n must be an integer in ["), std::string::npos) << msg;
  EXPECT_NE(msg.find("99999999999"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("finite"), std::string::npos) << msg;
}

TEST(YamlMap, Booleans) {
  const YamlMap m = YamlMap::from_string("a: true\nb: false\nc: True\nd: FALSE\n", "t.yaml");
  EXPECT_TRUE(m.boolean("a"));
  EXPECT_FALSE(m.boolean("b"));
  EXPECT_TRUE(m.boolean("c"));
  EXPECT_FALSE(m.boolean("d"));
  EXPECT_NO_THROW(m.finish());
  // YAML 1.1's yes/no/on/off are strings in YAML 1.2, and a quoted scalar is a string.
  expect_error("flag: yes\n", [](const YamlMap& m) { m.boolean("flag"); },
               {"t.yaml:1:", "flag must be true or false", "'yes'"});
  expect_error("flag: off\n", [](const YamlMap& m) { m.boolean("flag"); }, {"flag must be true or false", "'off'"});
  expect_error("flag: \"true\"\n", [](const YamlMap& m) { m.boolean("flag"); },
               {"t.yaml:1:", "flag must be true or false", "quoted string 'true'"});
  expect_error("a: 1\nflag: maybe\n", [](const YamlMap& m) { m.boolean("flag"); },
               {"t.yaml:2:", "flag must be true or false", "'maybe'"});
  expect_error("flag: {x: 1}\n", [](const YamlMap& m) { m.boolean("flag"); },
               {"t.yaml:1:", "flag must be true or false", "a mapping"});
}

TEST(YamlMap, TextWithChoices) {
  const YamlMap m = YamlMap::from_string("mode: force\nname: \"hello world\"\nnum: 5\n", "t.yaml");
  EXPECT_EQ(m.text("mode", {"count", "force"}), "force");
  EXPECT_EQ(m.text("name"), "hello world");
  EXPECT_EQ(m.text("num"), "5");
  EXPECT_NO_THROW(m.finish());
  expect_error("a: 1\nmode: sometimes\n",
               [](const YamlMap& m) {
                 m.text("mode", {"count", "force"});
               },
               {"t.yaml:2:", "mode must be one of [count, force], got 'sometimes'"});
  expect_error("mode: [a, b]\n", [](const YamlMap& m) { m.text("mode"); },
               {"t.yaml:1:", "mode must be a string", "a list"});
}

TEST(YamlMap, NumbersWithFixedSize) {
  const YamlMap m = YamlMap::from_string("hw: [4.0, 6.0]\nany: [1, 2, 3]\nnone: []\n", "t.yaml");
  EXPECT_EQ(m.numbers("hw", 2, Bound::left_open(0.0, 1e300)), (std::vector<double>{4.0, 6.0}));
  EXPECT_EQ(m.numbers("any", 0, kAny), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_TRUE(m.numbers("none", 0, kAny).empty());
  EXPECT_NO_THROW(m.finish());

  expect_error("a: 1\nhw: [1, 2, 3]\n", [](const YamlMap& m) { m.numbers("hw", 2, kAny); },
               {"t.yaml:2:", "hw must have 2 numbers, got 3"});
  expect_error("hw: 4\n", [](const YamlMap& m) { m.numbers("hw", 2, kAny); },
               {"t.yaml:1:", "hw must be a list of numbers", "'4'"});
  expect_error("hw: [1, -2]\n", [](const YamlMap& m) { m.numbers("hw", 2, Bound::left_open(0.0, 1e300)); },
               {"t.yaml:1:", "hw", "must be in (0, 1e+300], got -2"});
  // A bad element of a block list is located at its own line.
  expect_error("hw:\n  - 1\n  - abc\n", [](const YamlMap& m) { m.numbers("hw", 0, kAny); },
               {"t.yaml:3:", "hw[1]", "must be a number", "'abc'"});
}

TEST(YamlMap, NumberRows) {
  const YamlMap m = YamlMap::from_string("wp: [[3.0, 0.0], [6.89, 3.89]]\nblock:\n  - [1, 2]\n  - [3, 4]\n", "t.yaml");
  const auto wp = m.number_rows("wp", 2, 1000, kAny);
  ASSERT_EQ(wp.size(), 2u);
  EXPECT_EQ(wp[0], (std::vector<double>{3.0, 0.0}));
  EXPECT_EQ(wp[1], (std::vector<double>{6.89, 3.89}));
  const auto block = m.number_rows("block", 2, 1000, kAny);
  ASSERT_EQ(block.size(), 2u);
  EXPECT_EQ(block[1], (std::vector<double>{3.0, 4.0}));
  EXPECT_NO_THROW(m.finish());

  expect_error("a: 1\nwp:\n  - [1, 2]\n  - [1, 2, 3]\n", [](const YamlMap& m) { m.number_rows("wp", 2, 1000, kAny); },
               {"t.yaml:4:", "wp[1] must be a list of 2 numbers"});
  expect_error("wp: [[1, 2], 5]\n", [](const YamlMap& m) { m.number_rows("wp", 2, 1000, kAny); },
               {"t.yaml:1:", "wp[1] must be a list of 2 numbers", "'5'"});
  expect_error("wp: 5\n", [](const YamlMap& m) { m.number_rows("wp", 2, 1000, kAny); },
               {"t.yaml:1:", "wp must be a list of [2-number] rows"});
  expect_error("wp:\n  - [1, 2]\n  - [3, abc]\n", [](const YamlMap& m) { m.number_rows("wp", 2, 1000, kAny); },
               {"t.yaml:3:", "wp[1][1]", "must be a number", "'abc'"});
}

TEST(YamlMap, NestedMaps) {
  const std::string text =
      "rewards:\n"
      "  w_1: 0.5\n"
      "  inner:\n"
      "    k: 3\n";
  const YamlMap root = YamlMap::from_string(text, "t.yaml");
  const YamlMap r = root.map("rewards");
  EXPECT_DOUBLE_EQ(r.number("w_1", kAny), 0.5);
  const YamlMap inner = r.map("inner");
  EXPECT_EQ(inner.integer("k", kAny), 3);
  EXPECT_EQ(inner.file(), "t.yaml");
  EXPECT_NO_THROW(inner.finish());
  EXPECT_NO_THROW(r.finish());
  EXPECT_NO_THROW(root.finish());
  EXPECT_FALSE(root.map_opt("absent").has_value());
  ASSERT_TRUE(root.map_opt("rewards").has_value());

  expect_error("rewards: 3\n", [](const YamlMap& m) { m.map("rewards"); },
               {"t.yaml:1:", "rewards must be a mapping of keys", "'3'"});
  expect_error("a: 1\nrewards:\n  w_1: abc\n", [](const YamlMap& m) { m.map("rewards").number("w_1", kAny); },
               {"t.yaml:3:", "rewards.w_1 must be a number", "'abc'"});
  expect_error("a: 1\nrewards:\n  w_1: 1\n  inner:\n    k: 2.5\n",
               [](const YamlMap& m) { m.map("rewards").map("inner").integer("k", kAny); },
               {"t.yaml:5:", "rewards.inner.k must be an integer", "'2.5'"});
}

TEST(YamlMap, MapsList) {
  const std::string text =
      "name: x\n"
      "obstacles:\n"
      "  - {x: 1, size_x: 1.5}\n"
      "  - x: 2\n"
      "    size_x: -1\n";
  const YamlMap m = YamlMap::from_string(text, "t.yaml");
  const std::vector<YamlMap> obs = m.maps("obstacles", 1000);
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_DOUBLE_EQ(obs[0].number("x", kAny), 1.0);
  EXPECT_DOUBLE_EQ(obs[0].number("size_x", Bound::left_open(0.0, 1e300)), 1.5);
  EXPECT_DOUBLE_EQ(obs[1].number("x", kAny), 2.0);
  try {
    obs[1].number("size_x", Bound::left_open(0.0, 1e300));
    ADD_FAILURE() << "no UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:5: obstacles[1].size_x must be in (0, 1e+300], got -1"),
              std::string::npos)
        << e.what();
  }
  // An empty (null) list is no list entries; a non-mapping entry is an error at its line.
  EXPECT_TRUE(YamlMap::from_string("obstacles:\n", "t.yaml").maps("obstacles", 1000).empty());
  EXPECT_TRUE(YamlMap::from_string("obstacles: []\n", "t.yaml").maps("obstacles", 1000).empty());
  expect_error("obstacles:\n  - {x: 1}\n  - 7\n", [](const YamlMap& m) { m.maps("obstacles", 1000); },
               {"t.yaml:3:", "obstacles[1] must be a mapping", "'7'"});
  expect_error("obstacles: 7\n", [](const YamlMap& m) { m.maps("obstacles", 1000); },
               {"t.yaml:1:", "obstacles must be a list of mappings"});
  expect_error("a: 1\nobstacles:\n  - {x: 1}\n  - x: 2\n    colour: red\n",
               [](const YamlMap& m) {
                 for (const YamlMap& o : m.maps("obstacles", 1000)) {
                   o.number("x", kAny);
                   o.finish();
                 }
               },
               {"t.yaml:5:", "unknown key 'obstacles[1].colour'"});
}

TEST(YamlMap, OptionalKeysWithFallbacks) {
  const YamlMap m = YamlMap::from_string("a: 3\nflag: false\nmode: force\nk: 4\n", "t.yaml");
  EXPECT_TRUE(m.has("a"));
  EXPECT_FALSE(m.has("zz"));
  EXPECT_DOUBLE_EQ(m.number_or("a", 1.0, kAny), 3.0);
  EXPECT_DOUBLE_EQ(m.number_or("b", 1.5, kAny), 1.5);
  EXPECT_EQ(m.integer_or("k", 9, kAny), 4);
  EXPECT_EQ(m.integer_or("j", 9, kAny), 9);
  EXPECT_FALSE(m.boolean_or("flag", true));
  EXPECT_TRUE(m.boolean_or("other", true));
  EXPECT_EQ(m.text_or("mode", "count", {"count", "force"}), "force");
  EXPECT_EQ(m.text_or("mode2", "count", {"count", "force"}), "count");
  EXPECT_NO_THROW(m.finish());
  // A present optional key is still checked.
  expect_error("a: -1\n", [](const YamlMap& m) { m.number_or("a", 1.0, Bound::left_open(0.0, 1e300)); },
               {"t.yaml:1:", "a must be in (0, 1e+300], got -1"});
  expect_error("k: 2.5\n", [](const YamlMap& m) { m.integer_or("k", 1, kAny); }, {"t.yaml:1:", "k must be an integer"});
  expect_error("mode: x\n", [](const YamlMap& m) { m.text_or("mode", "count", {"count"}); },
               {"t.yaml:1:", "mode must be one of [count]"});
}

// ---- errors -----------------------------------------------------------------------------------------------

TEST(YamlMapErrors, UnknownKeyNamesKeyAndLine) {
  expect_error("a: 1\nb: 2\ncolour: red\n",
               [](const YamlMap& m) {
                 m.number("a", kAny);
                 m.number("b", kAny);
                 m.finish();
               },
               {"t.yaml:3:", "unknown key 'colour'"});
  expect_error("rewards:\n  w_1: 1\n  w_99: 2\n",
               [](const YamlMap& m) {
                 const YamlMap r = m.map("rewards");
                 r.number("w_1", kAny);
                 r.finish();
               },
               {"t.yaml:3:", "unknown key 'rewards.w_99'"});
}

TEST(YamlMapErrors, DuplicateKey) {
  expect_error("a: 1\nb: 2\na: 3\n",
               [](const YamlMap& m) {
                 m.number("a", kAny);
                 m.number("b", kAny);
                 m.finish();
               },
               {"t.yaml:3:", "duplicate key 'a'"});
  expect_error("paths:\n  R_wp: 0.5\n  n_p: 3\n  R_wp: 0.7\n",
               [](const YamlMap& m) {
                 const YamlMap p = m.map("paths");
                 p.number("R_wp", kAny);
                 p.integer("n_p", kAny);
                 p.finish();
               },
               {"t.yaml:4:", "duplicate key 'paths.R_wp'"});
}

TEST(YamlMapErrors, YamlSyntax) {
  expect_error("a: 1\nb: 2\n  c: 3\n", [](const YamlMap&) {}, {"t.yaml:3:", "YAML syntax error"});
  expect_error("a: 1\nb: 2\n\tc: 3\n", [](const YamlMap&) {}, {"t.yaml:3:", "YAML syntax error"});
  expect_error("a: 1\nb: 2\nc: {x: 1\n", [](const YamlMap&) {}, {"t.yaml:", "YAML syntax error"});
}

TEST(YamlMapErrors, TopLevelMustBeAMapping) {
  for (const std::string text : {"- 1\n- 2\n", "hello\n", "", "# only a comment\n", "[1, 2]\n"})
    expect_error(text, [](const YamlMap&) {}, {"t.yaml:1:", "the top level must be a mapping"});
}

TEST(YamlMapErrors, MissingRequiredKey) {
  expect_error("a: 1\n", [](const YamlMap& m) { m.number("b", kAny); }, {"t.yaml:1:", "b is required but missing"});
  // Inside a map, the error is located at the map (its first key).
  expect_error("a: 1\nrewards:\n  w_1: 1\n  w_2: 2\n", [](const YamlMap& m) { m.map("rewards").number("w_3", kAny); },
               {"t.yaml:3:", "rewards.w_3 is required but missing"});
  expect_error("a: 1\n", [](const YamlMap& m) { m.integer("n", kAny); }, {"t.yaml:1:", "n is required but missing"});
  expect_error("a: 1\n", [](const YamlMap& m) { m.boolean("f"); }, {"t.yaml:1:", "f is required but missing"});
  expect_error("a: 1\n", [](const YamlMap& m) { m.text("s"); }, {"t.yaml:1:", "s is required but missing"});
  expect_error("a: 1\n", [](const YamlMap& m) { m.numbers("v", 0, kAny); }, {"t.yaml:1:", "v is required but missing"});
  expect_error("a: 1\n", [](const YamlMap& m) { m.number_rows("v", 2, 1000, kAny); },
               {"t.yaml:1:", "v is required but missing"});
  expect_error("a: 1\n", [](const YamlMap& m) { m.map("m"); }, {"t.yaml:1:", "m is required but missing"});
  expect_error("a: 1\n", [](const YamlMap& m) { m.maps("m", 1000); }, {"t.yaml:1:", "m is required but missing"});
}

TEST(YamlMapErrors, EmptyValueIsLocatedAtItsKey) {
  // An empty value's node is marked at the next token; the error must still name the key's line.
  expect_error("a: 1\nb:\nc: 3\n", [](const YamlMap& m) { m.number("b", kAny); },
               {"t.yaml:2:", "b must be a number, got nothing"});
  expect_error("a: 1\nb:\n", [](const YamlMap& m) { m.number("b", kAny); }, {"t.yaml:2:", "b must be a number"});
  expect_error("a: 1\nrewards:\n  w_1:\n  w_2: 3\n", [](const YamlMap& m) { m.map("rewards").number("w_1", kAny); },
               {"t.yaml:3:", "rewards.w_1 must be a number, got nothing"});
  // A block value starts on the line after its key: the error names the key's line.
  expect_error("a: 1\nn:\n  x: 1\n", [](const YamlMap& m) { m.number("n", kAny); },
               {"t.yaml:2:", "n must be a number, got a mapping"});
}

TEST(YamlMapErrors, NonFiniteRejected) {
  for (const std::string v : {".nan", ".NaN", ".inf", "-.inf", ".Inf"}) {
    expect_error("a: 1\nx: " + v + "\n", [](const YamlMap& m) { m.number("x", kAny); },
                 {"t.yaml:2:", "x must be a finite number in [-1e+300, 1e+300], got " + v});
    expect_error("a: 1\nx: " + v + "\n", [](const YamlMap& m) { m.number("x", Bound::left_open(0.0, 1e300)); },
                 {"t.yaml:2:", "x must be a finite number in (0, 1e+300], got " + v});
  }
  expect_error("hw: [1, .nan]\n", [](const YamlMap& m) { m.numbers("hw", 0, kAny); }, {"t.yaml:1:", "hw", "finite"});
  expect_error("wp: [[1, .inf]]\n", [](const YamlMap& m) { m.number_rows("wp", 2, 1000, kAny); },
               {"t.yaml:1:", "wp", "finite"});
}

TEST(YamlMapErrors, WrongType) {
  expect_error("a: 1\nrewards:\n  w_1: abc\n", [](const YamlMap& m) { m.map("rewards").number("w_1", kAny); },
               {"t.yaml:3:", "rewards.w_1 must be a number, got 'abc'"});
  expect_error("x: [1, 2]\n", [](const YamlMap& m) { m.number("x", kAny); },
               {"t.yaml:1:", "x must be a number, got a list"});
  expect_error("x: {a: 1}\n", [](const YamlMap& m) { m.number("x", kAny); },
               {"t.yaml:1:", "x must be a number, got a mapping"});
  expect_error("x: true\n", [](const YamlMap& m) { m.number("x", kAny); },
               {"t.yaml:1:", "x must be a number", "'true'"});
  expect_error("x: 1.5m\n", [](const YamlMap& m) { m.number("x", kAny); },
               {"t.yaml:1:", "x must be a number", "'1.5m'"});
}

TEST(YamlMapErrors, FullPathInListOfMaps) {
  const std::string text =
      "obstacles:\n"
      "  - {x: 1, y: 1, size_x: 1}\n"
      "  - x: 2\n"
      "    y: 2\n"
      "    size_x: abc\n";
  expect_error(text,
               [](const YamlMap& m) {
                 for (const YamlMap& o : m.maps("obstacles", 1000)) o.number("size_x", Bound::left_open(0.0, 1e300));
               },
               {"t.yaml:5:", "obstacles[1].size_x must be a number", "'abc'"});
  expect_error("obstacles:\n  - {x: 1}\n  - {y: 2}\n",
               [](const YamlMap& m) {
                 for (const YamlMap& o : m.maps("obstacles", 1000)) o.number("x", kAny);
               },
               {"t.yaml:3:", "obstacles[1].x is required but missing"});
}

TEST(YamlMapErrors, FailAndLine) {
  const YamlMap m = YamlMap::from_string("# header\n\na: 1\nb: 2\n", "t.yaml");
  EXPECT_EQ(m.line("a"), 3);
  EXPECT_EQ(m.line("b"), 4);
  EXPECT_EQ(m.line("absent"), 3);  // the map itself: its first key
  try {
    m.fail("b", "must be odd, got 2");
    ADD_FAILURE() << "no UserError";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:4: b must be odd, got 2");
  }
}

TEST(YamlMapErrors, QuotedOrTaggedScalarsAreStrings) {
  expect_error("a: \"3\"\n", [](const YamlMap& m) { m.number("a", kAny); },
               {"t.yaml:1:", "a must be a number", "quoted string '3'"});
  expect_error("a: '7'\n", [](const YamlMap& m) { m.integer("a", kAny); },
               {"t.yaml:1:", "a must be an integer", "quoted string '7'"});
  expect_error("a: !!str 5\n", [](const YamlMap& m) { m.number("a", kAny); }, {"a must be a number", "tagged"});
  expect_error("a: [1, \"2\"]\n", [](const YamlMap& m) { m.numbers("a", 0, kAny); },
               {"t.yaml:1:", "a[1] must be a number", "quoted"});
  const YamlMap m = YamlMap::from_string("a: !!float 5\nb: !!int 6\nc: \"5\"\n", "t.yaml");
  EXPECT_DOUBLE_EQ(m.number("a", kAny), 5.0);
  EXPECT_EQ(m.integer("b", kAny), 6);
  EXPECT_EQ(m.text("c"), "5");
}

TEST(YamlMapErrors, NumbersAreDecimal) {
  // yaml-cpp reads 010 as 8 for an integer and as 10 for a double, and 0x10 as 16: neither is taken.
  for (const char* text : {"a: 010\n", "a: 0x10\n", "a: -012\n", "a: 0o17\n", "a: 0b11\n"}) {
    expect_error(text, [](const YamlMap& m) { m.integer("a", kAny); }, {"t.yaml:1:", "write numbers in decimal"});
    expect_error(text, [](const YamlMap& m) { m.number("a", kAny); }, {"t.yaml:1:", "a must be a number"});
  }
  const YamlMap m = YamlMap::from_string("a: 0\nb: 0.5\nc: -0.25\nd: +3\ne: 1e-3\n", "t.yaml");
  EXPECT_EQ(m.integer("a", kAny), 0);
  EXPECT_DOUBLE_EQ(m.number("b", kAny), 0.5);
  EXPECT_DOUBLE_EQ(m.number("c", kAny), -0.25);
  EXPECT_EQ(m.integer("d", kAny), 3);
  EXPECT_DOUBLE_EQ(m.number("e", kAny), 1e-3);
}

TEST(YamlMapErrors, DuplicateKeysAnywhereAreRefusedWhenParsed) {
  // Refused at parse time, also in a mapping no reader reads (a list element, an unread section).
  expect_error("a: 1\nlist:\n  - {x: 1, x: 2}\n", [](const YamlMap&) {}, {"t.yaml:3:", "duplicate key 'list[0].x'"});
  expect_error("s:\n  t:\n    u: 1\n    u: 2\n", [](const YamlMap&) {}, {"t.yaml:4:", "duplicate key 's.t.u'"});
  expect_error("a: 1\n[1, 2]: 3\n", [](const YamlMap&) {}, {"t.yaml:2:", "not a name"});
}

TEST(YamlMapErrors, AliasBombIsRefused) {
  // Nine levels of nine aliases: 9^9 nodes once expanded, a few hundred bytes of text.
  std::string text = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  char prev = 'a';
  for (char c = 'b'; c <= 'j'; ++c) {
    text += std::string(1, c) + ": &" + c + " [";
    for (int k = 0; k < 9; ++k) text += std::string(k ? ", *" : "*") + prev;
    text += "]\n";
    prev = c;
  }
  expect_error(text, [](const YamlMap&) {}, {"t.yaml:", "aliases expanded", "alias bomb"});
  // A few aliases are fine.
  const YamlMap m = YamlMap::from_string("a: &x 2.5\nb: *x\n", "t.yaml");
  EXPECT_DOUBLE_EQ(m.number("b", kAny), 2.5);
}

TEST(YamlMapErrors, DeepNestingIsRefused) {
  // An alias chain nests one level a line, past the parser's own depth guard: refused at 64 levels, by line.
  std::string chain = "x:\n  - &a0 [1]\n";
  for (int i = 1; i < 3000; ++i) chain += fmt::format("  - &a{} [*a{}]\n", i, i - 1);
  expect_error(chain, [](const YamlMap&) {}, {"t.yaml:", "nested more than 64 levels", "aliases expanded"});
  // Nested in the text itself, the parser's guard answers (yaml-cpp says only "bad file").
  const std::string flow = "x: " + std::string(600, '[') + std::string(600, ']') + "\n";
  expect_error(flow, [](const YamlMap&) {}, {"t.yaml:1:", "nested too deep for the parser"});
  // 64 levels are read.
  std::string ok = "x: " + std::string(63, '[') + "1" + std::string(63, ']') + "\n";
  EXPECT_TRUE(YamlMap::from_string(ok, "t.yaml").has("x"));
}

/// A temporary YAML file for load_file's overlays and --set; removed with the fixture.
class YamlFiles : public testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string error_of_load(const std::string& path, const std::vector<std::string>& sets = {}) {
    try {
      const YamlMap m = YamlMap::load_file(path, sets);
      const YamlMap s = m.map("system");
      s.number("L", kAny);
      s.number_or("mass", 1.0, kAny);
      s.finish();
      m.finish();
    } catch (const UserError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no UserError for " << path;
    return "";
  }
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("tandem_yaml_files_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(YamlFiles, DuplicateKeysInAnOverlayAreRefused) {
  write("base.yaml", "system:\n  L: 2.0\n  mass: 3.0\n");
  const std::string twice_l = write("l.yaml", "base: base.yaml\nsystem:\n  L: 2.5\n  L: 3.0\n");
  const std::string msg = error_of_load(twice_l);
  EXPECT_NE(msg.find(twice_l + ":4: duplicate key 'system.L'"), std::string::npos) << msg;
  const std::string twice_map = write("m.yaml", "base: base.yaml\nsystem:\n  L: 2.5\nsystem:\n  mass: 4\n");
  const std::string msg2 = error_of_load(twice_map);
  EXPECT_NE(msg2.find(twice_map + ":4: duplicate key 'system'"), std::string::npos) << msg2;
}

TEST_F(YamlFiles, SetErrorsNameTheSet) {
  const std::string base = write("base.yaml", "system:\n  L: 2.0\n  mass: 3.0\n");
  for (const auto& [set, part] : std::vector<std::pair<std::string, std::string>>{
           {"system.=3", "--set system.=3: KEY must be dot-separated names"},
           {".L=3", "--set .L=3: KEY must be dot-separated names"},
           {"system..L=3", "KEY must be dot-separated names"},
           {"system=3", "--set system=3: system is a section, not a value"},
           {"system.L=\"3\"", "--set system.L: system.L must be a number, got the quoted string '3'"},
           {"system.L=-x", "--set system.L: system.L must be a number"},
           {"system.nope=1", "--set: unknown key 'system.nope'"},
           {"=1", "--set: expected KEY=VALUE"},
       }) {
    const std::string msg = error_of_load(base, {set});
    EXPECT_NE(msg.find(part), std::string::npos) << set << ": " << msg;
    EXPECT_EQ(msg.find("base.yaml"), std::string::npos) << set << " blames the file: " << msg;
  }
  const std::string twice = error_of_load(base, {"system.L=3", "system.L=4"});
  EXPECT_NE(twice.find("--set system.L=4: system.L is set twice"), std::string::npos) << twice;
  const std::string dup = error_of_load(base, {"system.L={a: 1, a: 2}"});
  EXPECT_NE(dup.find("duplicate key 'system.L.a'"), std::string::npos) << dup;
  // One --set per key is applied and named without a line.
  const YamlMap m = YamlMap::load_file(base, {"system.L=4.5"});
  EXPECT_DOUBLE_EQ(m.map("system").number("L", kAny), 4.5);
  try {
    YamlMap::load_file(base, {"system.L=-4"}).map("system").number("L", Bound::closed(0.5, 10.0));
    ADD_FAILURE() << "no UserError";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "--set system.L: system.L must be in [0.5, 10], got -4");
  }
}

TEST(YamlMapErrors, LoadFile) {
  expect_error("a: 1\n", [](const YamlMap&) { YamlMap::load_file("/nonexistent/dir/x.yaml"); },
               {"/nonexistent/dir/x.yaml", "cannot read", "No such file or directory"});
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "tandem_yaml_reader_test.yaml";
  {
    std::ofstream out(p);
    out << "a: 1\nb: -2\n";
  }
  const YamlMap m = YamlMap::load_file(p.string());
  EXPECT_EQ(m.file(), p.string());
  try {
    m.number("b", Bound::left_open(0.0, 1e300));
    ADD_FAILURE() << "no UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":2: b must be in (0, 1e+300], got -2"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(p);
}

TEST(YamlMapErrors, TextMustBeUtf8WithoutControlCharacters) {
  expect_error("name: \"ab\xE9\xFF\"\n", [](const YamlMap& m) { m.text("name"); },
               {"t.yaml:1:", "name must be UTF-8 text, got byte 0xE9 at offset 2 in 'ab\\xE9\\xFF'"});
  expect_error("name: \"nul\\0\"\n", [](const YamlMap& m) { m.text("name"); },
               {"t.yaml:1:", "name must not hold control characters, got U+0000"});
  expect_error("kind: \"\xC0\xAF\"\n", [](const YamlMap& m) { m.text("kind", {"a", "b"}); }, {"must be UTF-8"});
  const YamlMap m = YamlMap::from_string("name: \"caf\xC3\xA9 \\t\"\nblock: |\n  two\n  lines\n", "t.yaml");
  EXPECT_EQ(m.text("name"), "caf\xC3\xA9 \t");
  EXPECT_EQ(m.text("block"), "two\nlines\n");
}

TEST(YamlMapErrors, FilesThatAreNotTextOrNotFilesAreNamed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tandem_yaml_reader_files";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
  };
  const auto error_of = [](const std::string& path) {
    try {
      YamlMap::load_file(path);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no UserError");
  };
  const std::string nul = write("nul.yaml", std::string("a: 1\nb: raw\0x\n", 14));
  EXPECT_EQ(error_of(nul), nul + ":2: a NUL byte at column 7 (YAML text holds none: is this a binary file?)");
  const std::string zero = write("zero.yaml", "base: /dev/zero\n");
  EXPECT_EQ(error_of(zero), zero + ":1: base: cannot read '/dev/zero': is a character device, not a regular file");
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  const std::string to_fifo = write("to_fifo.yaml", "base: fifo.yaml\n");
  EXPECT_NE(error_of(to_fifo).find("base: cannot read '" + (dir / "fifo.yaml").string() + "': is a FIFO"),
            std::string::npos);
  EXPECT_NE(error_of((dir / "fifo.yaml").string()).find("is a FIFO (named pipe), not a regular file"),
            std::string::npos);
  std::filesystem::create_symlink("loop.yaml", dir / "loop.yaml");
  EXPECT_NE(error_of((dir / "loop.yaml").string()).find("is a symbolic link loop"), std::string::npos);
  const std::string bom = write("bom.yaml",
                                "\xEF\xBB\xBF"
                                "a: 1\r\nb: x\r\n");
  EXPECT_EQ(YamlMap::load_file(bom).text("b"), "x");
  // UTF-16 with its byte order mark holds NUL bytes, and is YAML.
  const std::string utf16 = write("utf16.yaml", std::string("\xFF\xFE"
                                                            "b\0:\0 \0x\0\n\0",
                                                            12));
  EXPECT_EQ(YamlMap::load_file(utf16).text("b"), "x");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tandem
