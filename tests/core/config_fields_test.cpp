#include "core/config_fields.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/yaml_reader.h"

namespace tandem {
namespace {

enum class Colour { kRed, kBlue };
constexpr ChoiceNames<Colour, 2> kColourNames = {{{Colour::kRed, "red"}, {Colour::kBlue, "blue"}}};

// One key of every kind, as a section header declares them.
#define TEST_KEYS(X)                                                       \
  X(number, mass, Bound::left_open(0.0, 10.0), "a mass [kg]")              \
  X(integer, count, Bound::closed(1, limit), "at most `limit`")            \
  X(flag, on, "a switch")                                                  \
  X(text, file, "a path")                                                  \
  X(range, speed, Bound::closed(0.0, 2.0), "[lo, hi] [m/s]")               \
  X(array, rgb, 3, Bound::closed(0.0, 1.0), "a colour")                    \
  X(choice, colour, Colour, kColourNames, "red or blue")                   \
  X(number_at, noise_yaw, "yaw", Bound::closed(0.0, 1.0), "a renamed key") \
  X(flag_at, motion, "enabled", "a renamed switch")

struct TestSection {
  TEST_KEYS(TANDEM_CONFIG_MEMBER)
};

TestSection read_test(const YamlMap& m, int limit) {
  TestSection c;
  TEST_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

constexpr const char* kGood = R"(
mass: 2.5
count: 3
on: true
file: a.mlp
speed: [0.1, 0.6]
rgb: [0.2, 0.4, 0.6]
colour: blue
yaw: 0.05
enabled: false
)";

std::string with(const std::string& key, const std::string& value) {
  std::string s = kGood;
  const std::size_t at = s.find("\n" + key + ":");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t end = s.find('\n', at + 1);
  return s.substr(0, at) + "\n" + key + ": " + value + s.substr(end);
}

std::string error_of(const std::string& text, int limit = 5) {
  try {
    read_test(YamlMap::from_string(text, "t.yaml"), limit);
  } catch (const UserError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UserError for:\n" << text;
  return "";
}

TEST(ConfigFields, EveryKindIsReadIntoItsMember) {
  const TestSection c = read_test(YamlMap::from_string(kGood, "t.yaml"), 5);
  EXPECT_EQ(c.mass, 2.5);
  EXPECT_EQ(c.count, 3);
  EXPECT_TRUE(c.on);
  EXPECT_EQ(c.file, "a.mlp");
  EXPECT_EQ(c.speed[0], 0.1);
  EXPECT_EQ(c.speed[1], 0.6);
  EXPECT_EQ(c.rgb[2], 0.6);
  EXPECT_EQ(c.colour, Colour::kBlue);
  EXPECT_EQ(c.noise_yaw, 0.05);
  EXPECT_FALSE(c.motion);
}

TEST(ConfigFields, EachKindIsCheckedWhereTheListSaysSo) {
  EXPECT_NE(error_of(with("mass", "0")).find("t.yaml:2: mass must be in (0, 10], got 0"), std::string::npos)
      << error_of(with("mass", "0"));
  // A bound may use what the reader has in scope.
  EXPECT_NE(error_of(kGood, 2).find("count must be in [1, 2], got 3"), std::string::npos) << error_of(kGood, 2);
  EXPECT_NE(error_of(with("speed", "[0.6, 0.1]")).find("lo <= hi"), std::string::npos);
  EXPECT_NE(error_of(with("rgb", "[0.2, 0.4]")).find("rgb"), std::string::npos);
  const std::string colour = error_of(with("colour", "green"));
  EXPECT_NE(colour.find("colour"), std::string::npos) << colour;
  EXPECT_NE(colour.find("red"), std::string::npos) << colour;
  EXPECT_NE(colour.find("blue"), std::string::npos) << colour;
  EXPECT_NE(error_of(with("yaw", "2")).find("yaw must be in [0, 1], got 2"), std::string::npos);
  EXPECT_NE(error_of(with("on", "1")).find("on"), std::string::npos);
}

TEST(ConfigFields, MissingAndUnknownKeysAreNamed) {
  std::string missing = kGood;
  missing.erase(missing.find("file: a.mlp\n"), std::string("file: a.mlp\n").size());
  EXPECT_NE(error_of(missing).find("file"), std::string::npos) << error_of(missing);
  EXPECT_NE(error_of(std::string(kGood) + "mas: 1\n").find("mas"), std::string::npos);
}

TEST(ConfigFields, TheReferenceListsEveryKeyWithItsYamlName) {
  const int limit = 5;
  (void)limit;
  const std::vector<ConfigKeyDoc> docs = {TEST_KEYS(TANDEM_CONFIG_DOC)};
  ASSERT_EQ(docs.size(), 9u);
  EXPECT_EQ(docs[0].kind, "number");
  EXPECT_EQ(docs[0].name, "mass");
  EXPECT_EQ(docs[0].bound, "Bound::left_open(0.0, 10.0)");
  EXPECT_EQ(docs[0].doc, "a mass [kg]");
  EXPECT_EQ(docs[1].bound, "Bound::closed(1, limit)");
  EXPECT_EQ(docs[2].bound, "");
  EXPECT_EQ(docs[5].kind, "array of 3");
  EXPECT_EQ(docs[6].bound, "red | blue");
  EXPECT_EQ(docs[7].name, "yaw");  // the YAML key, not the member
  EXPECT_EQ(docs[8].name, "enabled");
  std::vector<ConfigKeyDoc> all;
  append_keys(all, "noise.", {docs[7]});
  EXPECT_EQ(all.at(0).name, "noise.yaw");
}

}  // namespace
}  // namespace tandem
