#include <gtest/gtest.h>

#include "servotree/util/utf8.hpp"

using servotree::util::toValidUtf8;
using servotree::util::validUtf8Prefix;

TEST(Utf8, EveryInvalidByteIsReplacedOnceAndValidTextIsKept) {
  const std::string r = "\xEF\xBF\xBD";
  EXPECT_EQ(toValidUtf8("plain \xc3\xa9"), "plain \xc3\xa9");
  EXPECT_EQ(toValidUtf8("\xe2\x82 x"), r + r + " x");                // a truncated sequence: one per byte
  EXPECT_EQ(toValidUtf8("\xf4\x90\x80\x80"), r + r + r + r);         // past U+10FFFF
  EXPECT_EQ(toValidUtf8("\xc0\xaf"), r + r);                         // an overlong '/'
  EXPECT_EQ(toValidUtf8("\xed\xa0\x80"), r + r + r);                 // a surrogate
}

TEST(Utf8, ThePrefixIsCutOnACharacterBoundary) {
  EXPECT_EQ(validUtf8Prefix("ab\xc3\xa9" "cd"), 6u);
  EXPECT_EQ(validUtf8Prefix("ab\xc3\xa9" "cd", 3), 2u);  // never half of the é
  EXPECT_EQ(validUtf8Prefix("ab\xff" "cd"), 2u);
}
