// SPDX-License-Identifier: MIT
// Runs every file of tests/data/broken through its reader and checks the error against
// tests/data/broken/EXPECTED.tsv (file, expected line, expected message substring).

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/ground_truth_reader.h"
#include "core/io/parse_error.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <string>
#include <vector>

using namespace motioncuts;

namespace {

struct BrokenCase {
    std::string file;
    int line = 0;
    std::string substring;
};

// Keeps test names readable (gtest would otherwise print the struct's bytes).
void PrintTo(const BrokenCase& c, std::ostream* os) { *os << c.file; }

std::filesystem::path brokenDir() { return test::testDataDir() / "broken"; }

std::vector<BrokenCase> loadTable()
{
    std::vector<BrokenCase> cases;
    std::ifstream in(brokenDir() / "EXPECTED.tsv");
    std::string row;
    while (std::getline(in, row)) {
        if (row.empty() || row[0] == '#')
            continue;
        const size_t a = row.find('\t');
        const size_t b = row.find('\t', a + 1);
        if (a == std::string::npos || b == std::string::npos)
            continue; // reported by EveryFileIsListed
        cases.push_back({row.substr(0, a), std::stoi(row.substr(a + 1, b - a - 1)), row.substr(b + 1)});
    }
    return cases;
}

void readBroken(const std::string& path)
{
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".asf") {
        AsfReader::readFile(path);
    } else if (ext == ".amc") {
        const Skeleton skeleton = AsfReader::readFile((test::testDataDir() / "asf" / "minimal.asf").string());
        AmcReader::readFile(path, skeleton);
    } else {
        GroundTruthReader::read(path);
    }
}

class BrokenFile : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenFile, GivesItsExpectedError)
{
    const BrokenCase& c = GetParam();
    const std::string path = (brokenDir() / c.file).string();
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    try {
        readBroken(path);
        FAIL() << c.file << " was accepted; expected: " << c.substring;
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), path);
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_NE(e.message().find(c.substring), std::string::npos)
            << "got:      " << e.what() << "\nexpected: " << c.substring;
    }
}

std::string caseName(const ::testing::TestParamInfo<BrokenCase>& info)
{
    std::string name = info.param.file;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)))
            ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenFile, ::testing::ValuesIn(loadTable()), caseName);

TEST(BrokenCorpus, EveryFileIsListedAndEveryRowIsWellFormed)
{
    std::set<std::string> listed;
    for (const BrokenCase& c : loadTable()) {
        EXPECT_FALSE(c.substring.empty()) << c.file;
        EXPECT_TRUE(listed.insert(c.file).second) << "listed twice: " << c.file;
    }
    EXPECT_GE(listed.size(), 40u);
    for (const auto& entry : std::filesystem::directory_iterator(brokenDir())) {
        const std::string name = entry.path().filename().string();
        if (name != "EXPECTED.tsv") {
            EXPECT_TRUE(listed.count(name)) << name << " has no row in EXPECTED.tsv";
        }
    }
}

} // namespace
