// SPDX-License-Identifier: MIT
#include "core/io/csv_writer.h"

#include "core/io/csv_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace motioncuts;

namespace {

TEST(CsvWriter, QuotesOnlyWhatNeedsIt)
{
    EXPECT_EQ(CsvWriter::field("walk"), "walk");
    EXPECT_EQ(CsvWriter::field(""), "");
    EXPECT_EQ(CsvWriter::field("in the middle"), "in the middle");
    EXPECT_EQ(CsvWriter::field("über"), "über");
    EXPECT_EQ(CsvWriter::field("punch, hard"), "\"punch, hard\"");
    EXPECT_EQ(CsvWriter::field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(CsvWriter::field("a\nb"), "\"a\nb\"");
    EXPECT_EQ(CsvWriter::field("a\rb"), "\"a\rb\"");
    EXPECT_EQ(CsvWriter::field(" lead"), "\" lead\"");
    EXPECT_EQ(CsvWriter::field("trail "), "\"trail \"");
    EXPECT_EQ(CsvWriter::field("\ttab"), "\"\ttab\"");
    EXPECT_EQ(CsvWriter::field("in\tside"), "in\tside");
    EXPECT_EQ(CsvWriter::field("#1"), "\"#1\"");
    EXPECT_EQ(CsvWriter::field("no#1"), "no#1");
}

TEST(CsvWriter, BuildsRows)
{
    CsvWriter csv;
    csv.add("clip").add("frames").endRow();
    csv.add("a, b.amc").add(120).endRow();
    csv.add("x").addRaw("0.500").endRow();
    EXPECT_EQ(csv.text(), "clip,frames\n\"a, b.amc\",120\nx,0.500\n");
}

TEST(CsvWriter, CsvReaderReadsBackEveryField)
{
    const std::vector<std::string> fields = {"plain", "", "comma, inside", "\"quoted\"", "two\nlines", "cr\r\nlf",
                                             " lead", "trail\t", "tab\tinside", "# not a comment", "Grüße",
                                             "\xff\xfe bad utf8", "\"", ","};
    CsvWriter csv;
    for (const std::string& f : fields)
        csv.add(f);
    csv.endRow();
    csv.add("#second").endRow();
    CsvReader reader(csv.text(), "t.csv");
    ASSERT_TRUE(reader.next());
    ASSERT_EQ(reader.size(), fields.size());
    for (size_t i = 0; i < fields.size(); ++i)
        EXPECT_EQ(reader[i], fields[i]) << i;
    ASSERT_TRUE(reader.next());
    EXPECT_EQ(reader[0], "#second");
    EXPECT_FALSE(reader.next());
}

} // namespace
