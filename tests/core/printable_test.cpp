#include "formation/printable.h"

#include <gtest/gtest.h>

using formation::printableLine;

TEST(PrintableLine, KeepsAsciiAndWellFormedUtf8) {
    EXPECT_EQ(printableLine("robots[3].theta: must be finite"), "robots[3].theta: must be finite");
    EXPECT_EQ(printableLine("κ \xe2\x80\x94 \xf0\x9f\x98\x80"), "κ \xe2\x80\x94 \xf0\x9f\x98\x80");
}

TEST(PrintableLine, EscapesControlCharacters) {
    EXPECT_EQ(printableLine(std::string("a\nb\tc\x7f", 6) + std::string(1, '\0')), "a\\x0ab\\x09c\\x7f\\x00");
}

TEST(PrintableLine, EscapesBytesThatAreNotUtf8) {
    EXPECT_EQ(printableLine("\xff"), "\\xff");
    EXPECT_EQ(printableLine("\xc3"), "\\xc3");  // a lead byte at the end
    EXPECT_EQ(printableLine("\xc3("), "\\xc3(");  // no continuation byte
    EXPECT_EQ(printableLine("\xc0\xaf"), "\\xc0\\xaf");  // overlong '/'
    EXPECT_EQ(printableLine("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");  // overlong, 3 bytes
    EXPECT_EQ(printableLine("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a UTF-16 surrogate
    EXPECT_EQ(printableLine("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
    EXPECT_EQ(printableLine("\xed\x9f\xbf"), "\xed\x9f\xbf");  // U+D7FF, just below the surrogates
}
