// SPDX-License-Identifier: MIT
#include "core/io/text_scanner.h"

#include "core/io/parse_error.h"

#include <gtest/gtest.h>

#include <string>

using motioncuts::ParseError;
using motioncuts::TextScanner;

namespace {

TEST(TextScanner, SplitsLinesAndTokensWithCrLfTabsBomAndComments)
{
    const std::string text = "\xEF\xBB\xBF" "alpha\tbeta  # comment\r\n\r\n  gamma(1 2)\nlast";
    TextScanner scanner(text, "t.txt", "()");
    ASSERT_TRUE(scanner.nextContentLine());
    EXPECT_EQ(scanner.lineNumber(), 1);
    EXPECT_EQ(scanner.nextToken(), "alpha");
    const std::string_view beta = scanner.nextToken();
    EXPECT_EQ(beta, "beta");
    EXPECT_EQ(scanner.columnOf(beta), 7);
    EXPECT_EQ(scanner.nextToken(), "");
    ASSERT_TRUE(scanner.nextContentLine());
    EXPECT_EQ(scanner.lineNumber(), 3);
    EXPECT_EQ(scanner.nextToken(), "gamma");
    EXPECT_EQ(scanner.nextToken(), "1");
    EXPECT_EQ(scanner.nextToken(), "2");
    EXPECT_TRUE(scanner.lineDone());
    ASSERT_TRUE(scanner.nextLine());
    EXPECT_EQ(scanner.line(), "last");
    EXPECT_FALSE(scanner.nextLine());
}

TEST(TextScanner, PushBackReturnsTheSameLineAgain)
{
    TextScanner scanner("a\nb\n", "t.txt");
    ASSERT_TRUE(scanner.nextLine());
    ASSERT_TRUE(scanner.nextLine());
    EXPECT_EQ(scanner.line(), "b");
    scanner.pushBack();
    ASSERT_TRUE(scanner.nextLine());
    EXPECT_EQ(scanner.line(), "b");
    EXPECT_EQ(scanner.lineNumber(), 2);
}

TEST(TextScanner, NulByteIsReportedWithLineAndColumn)
{
    const std::string text("ok\nab\0c\n", 8);
    try {
        TextScanner scanner(text, "bin.dat");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.column(), 3);
        EXPECT_NE(std::string(e.what()).find("binary data"), std::string::npos) << e.what();
    }
}

TEST(TextScanner, LineLongerThanOneMibIsAnError)
{
    std::string text = "short\n" + std::string(TextScanner::kMaxLineBytes + 1, 'x') + "\nafter\n";
    TextScanner scanner(text, "long.txt");
    ASSERT_TRUE(scanner.nextLine());
    try {
        scanner.nextLine();
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_NE(std::string(e.what()).find("longer than the 1 MiB limit"), std::string::npos);
    }
}

TEST(TextScanner, LineOfExactlyOneMibWithCrLfIsAccepted)
{
    const std::string text = std::string(TextScanner::kMaxLineBytes, 'y') + "\r\nz";
    TextScanner scanner(text, "edge.txt");
    ASSERT_TRUE(scanner.nextLine());
    EXPECT_EQ(scanner.line().size(), TextScanner::kMaxLineBytes);
    ASSERT_TRUE(scanner.nextLine());
    EXPECT_EQ(scanner.line(), "z");
}

TEST(TextScanner, NumbersAreCheckedForSyntaxFinitenessAndRange)
{
    TextScanner scanner("1.5 +2 -3e2 abc nan inf 2e6 1e999\n", "n.txt");
    ASSERT_TRUE(scanner.nextLine());
    EXPECT_DOUBLE_EQ(scanner.nextDouble("v"), 1.5);
    EXPECT_DOUBLE_EQ(scanner.nextDouble("v"), 2.0);
    EXPECT_DOUBLE_EQ(scanner.nextDouble("v"), -300.0);
    for (const char* expected : {"expected a number", "finite", "finite", "out of range", "finite"}) {
        try {
            scanner.nextDouble("v");
            FAIL() << "no error for " << expected;
        } catch (const ParseError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
            EXPECT_GT(e.column(), 0);
        }
    }
    EXPECT_THROW(scanner.nextDouble("v"), ParseError); // line ends early
}

TEST(TextScanner, QuoteTruncatesLongTokens)
{
    const std::string quoted = TextScanner::quote(std::string(1000, 'q'));
    EXPECT_LT(quoted.size(), 50u);
    EXPECT_NE(quoted.find("..."), std::string::npos);
}

} // namespace
