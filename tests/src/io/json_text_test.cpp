#include "io/json_text.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"

namespace lab2road {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_json_text(text, "in.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(JsonText, ParsesAnOrdinaryDocument) {
  const auto document = parse_json_text(R"({"a": [1, {"b": "[[[["}], "c": 2.5})", "in.json");
  EXPECT_EQ(document.at("c").get<double>(), 2.5);
}

TEST(JsonText, RefusesNestingDeeperThanTheLimitBeforeParsing) {
  // 100 000 levels (200 KB) overflowed the stack in the library's recursive dump.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string message = error_of(deep);
  EXPECT_TRUE(contains(message, "in.json: ")) << message;
  EXPECT_TRUE(contains(message, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels")) << message;
  // At the limit it parses; brackets inside strings do not count.
  const std::string at_limit = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_EQ(error_of(at_limit), "");
  EXPECT_EQ(error_of("{\"k\": \"" + std::string(1000, '{') + "\"}"), "");
}

TEST(JsonText, SyntaxAndNumberErrorsNameTheFileAndTheLine) {
  const std::string syntax = error_of("{\n  \"a\": 1,\n  \"b\": }\n");
  EXPECT_TRUE(contains(syntax, "in.json: line 3")) << syntax;
  EXPECT_TRUE(contains(syntax, "not valid JSON")) << syntax;
  // A number beyond the double range: the library's message alone named neither file nor place.
  const std::string overflow = error_of("{\n  \"capacity_cc\": 1e400\n}\n");
  EXPECT_TRUE(contains(overflow, "in.json: line 2")) << overflow;
  EXPECT_TRUE(contains(overflow, "1e400")) << overflow;
}

TEST(JsonText, DescribesAContainerBySizeNotByItsContent) {
  nlohmann::json big = nlohmann::json::array();
  for (int i = 0; i < 10000; ++i) big.push_back(i);
  EXPECT_EQ(describe_json(big), "array of 10000 values");
  EXPECT_EQ(describe_json(nlohmann::json::object()), "object of 0 keys");
  EXPECT_LE(describe_json(std::string(5000, 'x')).size(), 60u);
  EXPECT_EQ(describe_json(nlohmann::json(3)), "number 3");
}

}  // namespace
}  // namespace lab2road
