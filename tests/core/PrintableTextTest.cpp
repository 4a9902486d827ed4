#include <handson/core/PrintableText.h>

#include <gtest/gtest.h>

namespace handson {
namespace {

TEST(PrintableText, ControlBytesAndNonAsciiAreEscapedAndLongTextIsCut) {
    EXPECT_EQ(printable("Leap 5.1"), "Leap 5.1");
    // a terminal escape (clear screen, red), a bell, a line break, a quote
    EXPECT_EQ(printable("\x1b[2J\x1b[31mowned\a\n\"x\""),
              "\\x1B[2J\\x1B[31mowned\\x07\\n\\\"x\\\"");
    EXPECT_EQ(printable("\xff\xfe"), "\\xFF\\xFE");
    const std::string flood(10000, 'A');
    EXPECT_EQ(printable(flood, 80), std::string(80, 'A') + "...");
    EXPECT_EQ(quotedPrintable("a\tb"), "\"a\\tb\"");
}

}  // namespace
}  // namespace handson
