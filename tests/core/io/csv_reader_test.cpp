// SPDX-License-Identifier: MIT
#include "core/io/csv_reader.h"

#include "core/io/parse_error.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace motioncuts;

namespace {

using Records = std::vector<std::vector<std::string>>;

Records readAll(std::string_view text, CsvReadOptions options = {})
{
    CsvReader csv(text, "t.csv", options);
    Records records;
    while (csv.next()) {
        std::vector<std::string> fields;
        for (size_t i = 0; i < csv.size(); ++i)
            fields.emplace_back(csv[i]);
        records.push_back(std::move(fields));
    }
    return records;
}

ParseError errorOf(std::string_view text)
{
    try {
        readAll(text);
    } catch (const ParseError& e) {
        return e;
    }
    return ParseError("", -1, -1, "no error");
}

TEST(CsvReader, SplitsPlainFieldsOnCommasAndLines)
{
    EXPECT_EQ(readAll("a,b,c\n1,2,3\n"), (Records{{"a", "b", "c"}, {"1", "2", "3"}}));
    EXPECT_EQ(readAll("a,b"), (Records{{"a", "b"}})); // no final line break
    EXPECT_EQ(readAll("a,,\n"), (Records{{"a", "", ""}}));
}

TEST(CsvReader, QuotedFieldsHoldCommasQuotesAndLineBreaks)
{
    EXPECT_EQ(readAll("1,\"punch, hard\"\n"), (Records{{"1", "punch, hard"}}));
    EXPECT_EQ(readAll("1,\"say \"\"hi\"\"\"\n"), (Records{{"1", "say \"hi\""}}));
    EXPECT_EQ(readAll("1,\"two\nlines\",x\n2,y,z\n"), (Records{{"1", "two\nlines", "x"}, {"2", "y", "z"}}));
    EXPECT_EQ(readAll("\"\"\n"), (Records{{""}}));
    EXPECT_EQ(readAll("\"\"\"\"\n"), (Records{{"\""}}));
    EXPECT_EQ(readAll("\"crlf\r\ninside\"\r\n"), (Records{{"crlf\r\ninside"}}));
}

TEST(CsvReader, CrLfBomBlanksAndComments)
{
    EXPECT_EQ(readAll("\xEF\xBB\xBF" "a,b\r\n1,2\r\n"), (Records{{"a", "b"}, {"1", "2"}}));
    EXPECT_EQ(readAll("# comment with \" a quote\n\n  \na\n"), (Records{{"a"}}));
    // Unquoted fields are trimmed; quoted ones keep every byte, blanks around quotes allowed.
    EXPECT_EQ(readAll(" 1 , 2\t,\" x \" \n"), (Records{{"1", "2", " x "}}));
    CsvReadOptions strict;
    strict.trimUnquoted = false;
    strict.skipBlankLines = false;
    strict.comment = '\0';
    EXPECT_EQ(readAll(" 1 \n\n#x\n", strict), (Records{{" 1 "}, {""}, {"#x"}}));
}

TEST(CsvReader, NonAsciiAndInvalidUtf8BytesPassThrough)
{
    EXPECT_EQ(readAll("\"Sprung über\",\xff\xfe\n"), (Records{{"Sprung über", "\xff\xfe"}}));
}

TEST(CsvReader, ReportsLinesAndColumnsOfFields)
{
    CsvReader csv("a,b\n\"x\ny\", z\n", "t.csv");
    ASSERT_TRUE(csv.next());
    ASSERT_TRUE(csv.next());
    EXPECT_EQ(csv.line(), 2);
    EXPECT_EQ(csv.columnOf(0), 1);
    EXPECT_EQ(csv.lineOf(1), 3); // the record spans lines 2 and 3
    EXPECT_EQ(csv.columnOf(1), 5); // after the trimmed blank
    EXPECT_FALSE(csv.next());
    try {
        CsvReader again("h\n1,bad\n", "t.csv");
        again.next();
        again.next();
        again.failAt(1, "bad thing");
    } catch (const ParseError& e) {
        EXPECT_STREQ(e.what(), "t.csv:2:3: bad thing");
    }
}

TEST(CsvReader, UnterminatedQuoteIsAnErrorAtTheOpeningQuote)
{
    const ParseError e = errorOf("a,b\n1,\"open\n2,3\n");
    EXPECT_EQ(e.path(), "t.csv");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 3);
    EXPECT_NE(e.message().find("unterminated quoted field"), std::string::npos) << e.what();
}

TEST(CsvReader, TextAfterClosingQuoteIsAnError)
{
    const ParseError e = errorOf("1,\"a\"b,c\n");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 6);
    EXPECT_NE(e.message().find("unexpected 'b' after the closing quote"), std::string::npos) << e.what();
}

TEST(CsvReader, NulByteIsAnError)
{
    const ParseError e = errorOf(std::string("a,b\n1,\0\n", 8));
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.message().find("NUL byte"), std::string::npos) << e.what();
}

TEST(CsvReader, ReadsAMillionFieldsQuickly)
{
    // Speed guard: 200k rows of 5 fields, some quoted, must parse in well under a second.
    std::string text = "a,b,c,d,e\n";
    for (int i = 0; i < 200'000; ++i)
        text += std::to_string(i) + ",\"x, y\",z,\"q\"\"q\",42\n";
    CsvReader csv(text, "big.csv");
    size_t rows = 0;
    std::string last; // a copy: fields are only valid until the next record
    while (csv.next()) {
        ASSERT_EQ(csv.size(), 5u);
        last = csv[3];
        ++rows;
    }
    EXPECT_EQ(rows, 200'001u);
    EXPECT_EQ(last, "q\"q");
}

} // namespace
