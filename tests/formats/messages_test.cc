// Quoted input in messages is bounded and printable (quote_input).
#include <gtest/gtest.h>

#include <string>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

TEST(QuoteInput, ShortPrintableTextIsQuotedAsIs) { EXPECT_EQ(quote_input("1547131046710002 1"), "'1547131046710002 1'"); }

TEST(QuoteInput, LongTextIsCutWithItsLength) {
  const std::string q = quote_input(std::string(5000000, '9'));
  EXPECT_EQ(q, "'" + std::string(120, '9') + "'... (5000000 bytes)");
}

TEST(QuoteInput, NonPrintableBytesAreEscaped) {
  EXPECT_EQ(quote_input(std::string("a\x01\x1b[2J\xff\x7f", 8)), "'a\\x01\\x1B[2J\\xFF\\x7F'");
  EXPECT_EQ(quote_input(std::string("\0", 1)), "'\\x00'");
}

TEST(QuoteInput, AByteOrderMarkIsNamed) {
  EXPECT_EQ(quote_input("\xEF\xBB\xBF" "1 2"), "a UTF-8 byte order mark, then '1 2'");
}

TEST(QuoteInput, TheLimitCountsBytesAfterTheMark) { EXPECT_EQ(quote_input("abcdef", 3), "'abc'... (6 bytes)"); }

}  // namespace
}  // namespace steadymap
