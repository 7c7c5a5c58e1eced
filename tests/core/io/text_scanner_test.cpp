// SPDX-License-Identifier: MIT
#include "core/io/text_scanner.h"

#include "core/io/parse_error.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <random>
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

TEST(TextScanner, ShortDecimalFastPathIsBitIdenticalToFromChars)
{
    std::mt19937_64 rng(20240601);
    std::uniform_int_distribution<int> digitsDist(1, 19), pointDist(0, 19), expDist(-30, 30), formDist(0, 3);
    char buffer[64];
    int fastTaken = 0;
    for (int i = 0; i < 200'000; ++i) {
        // Random decimal text: sign, 1..19 digits, optional point and exponent (CMU style e-015 too).
        std::string text = (rng() & 1) ? "-" : "";
        const int digits = digitsDist(rng);
        const int point = pointDist(rng);
        for (int d = 0; d < digits; ++d) {
            if (d == point && d > 0)
                text += '.';
            text += char('0' + rng() % 10);
        }
        const int form = formDist(rng);
        if (form == 1)
            text += "e" + std::to_string(expDist(rng));
        else if (form == 2)
            std::snprintf(buffer, sizeof buffer, "e%+04d", expDist(rng)), text += buffer;
        double fast = 0.0, reference = 0.0;
        const char* stop = nullptr;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), reference);
        ASSERT_EQ(ec, std::errc()) << text;
        if (TextScanner::parseShortDecimal(text.data(), text.data() + text.size(), fast, stop)) {
            ++fastTaken;
            ASSERT_EQ(stop, end) << text;
            ASSERT_EQ(std::memcmp(&fast, &reference, sizeof fast), 0) << text << ": " << fast << " vs " << reference;
        }
    }
    EXPECT_GT(fastTaken, 50'000); // the fast path must actually be exercised
}

TEST(TextScanner, ShortDecimalFastPathDeclinesWhatItCannotDoExactly)
{
    double v = 0.0;
    const char* stop = nullptr;
    for (const char* text : {"nan", "inf", "", "-", ".", "1e", "1e+", "12345678901234567890", "1.2345678901234567890",
                             "9007199254740993", "1e23", "1e-23", "abc"}) {
        EXPECT_FALSE(TextScanner::parseShortDecimal(text, text + std::strlen(text), v, stop)) << text;
    }
    const char* text = "-88.1261 rest";
    ASSERT_TRUE(TextScanner::parseShortDecimal(text, text + std::strlen(text), v, stop));
    EXPECT_EQ(v, -88.1261);
    EXPECT_EQ(stop, text + 8);
}

TEST(TextScanner, QuoteTruncatesLongTokens)
{
    const std::string quoted = TextScanner::quote(std::string(1000, 'q'));
    EXPECT_LT(quoted.size(), 50u);
    EXPECT_NE(quoted.find("..."), std::string::npos);
}

} // namespace
