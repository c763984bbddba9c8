#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "servotree/util/json_text.hpp"

using servotree::util::jsonString;

TEST(JsonText, QuotesBackslashesAndControlCharactersAreEscaped) {
  EXPECT_EQ(jsonString("plain"), "\"plain\"");
  EXPECT_EQ(jsonString("say \"hi\"\\"), "\"say \\\"hi\\\"\\\\\"");
  EXPECT_EQ(jsonString("a\nb\tc\r"), "\"a\\nb\\tc\\r\"");
  EXPECT_EQ(jsonString(std::string("\x01", 1)), "\"\\u0001\"");
  EXPECT_EQ(jsonString(std::string("\0", 1)), "\"\\u0000\"");
}

TEST(JsonText, InvalidUtf8BecomesTheReplacementCharacterAndStillParses) {
  const std::string broken = "scene \xff\xfe end";
  const std::string literal = jsonString(broken);
  const auto parsed = nlohmann::json::parse(literal);
  EXPECT_EQ(parsed.get<std::string>().find("scene "), 0u);
  EXPECT_NE(parsed.get<std::string>().find("\xEF\xBF\xBD"), std::string::npos) << literal;
  // Valid UTF-8 is kept as it is.
  EXPECT_EQ(jsonString("dreieck \xE2\x96\xB3"), "\"dreieck \xE2\x96\xB3\"");
}
