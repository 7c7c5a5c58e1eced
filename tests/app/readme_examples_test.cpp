// SPDX-License-Identifier: MIT
// Runs every `motioncuts-cli ...` command of README.md's ```sh blocks against the built binary,
// so the README cannot drift from the command line. `../shared/data` becomes the
// MOTIONCUTS_SHARED_DATA folder, and each command runs in a fresh temporary folder, so the
// files it writes land there. A command marked with a trailing `# not run` is listed but skipped.
#include "tests/support/read_bytes.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

struct ReadmeCommand {
    int line = 0;         ///< 1-based line of README.md where the command starts
    std::string command;  ///< continuation lines joined
};

// Short, so CTest names stay readable; the failure message shows the whole command.
void PrintTo(const ReadmeCommand& c, std::ostream* os) { *os << "README.md:" << c.line; }

bool startsWithProgram(const std::string& command)
{
    const std::string first = command.substr(0, command.find(' '));
    const std::string name = "motioncuts-cli";
    return first == name || (first.size() > name.size() && first.ends_with("/" + name));
}

/// The motioncuts-cli commands of README.md's ```sh blocks, in order.
std::vector<ReadmeCommand> readmeCommands()
{
    std::ifstream in(MOTIONCUTS_README_PATH);
    std::vector<ReadmeCommand> commands;
    std::string line;
    bool inSh = false;
    int number = 0;
    ReadmeCommand pending;
    while (std::getline(in, line)) {
        ++number;
        if (line.starts_with("```")) {
            inSh = !inSh && line == "```sh";
            continue;
        }
        if (!inSh)
            continue;
        if (pending.line == 0) {
            const size_t start = line.find_first_not_of(' ');
            if (start == std::string::npos || !startsWithProgram(line.substr(start)))
                continue;
            pending.line = number;
            line = line.substr(start);
        }
        const bool continued = !line.empty() && line.back() == '\\';
        pending.command += continued ? line.substr(0, line.size() - 1) : line;
        if (!continued) {
            commands.push_back(pending);
            pending = {};
        }
    }
    return commands;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to)
{
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

TEST(ReadmeExamples, TheReadmeHasCommandExamples)
{
    const std::vector<ReadmeCommand> commands = readmeCommands();
    EXPECT_GE(commands.size(), 6u);
    size_t notRun = 0;
    for (const ReadmeCommand& c : commands)
        notRun += c.command.find("# not run") != std::string::npos;
    EXPECT_LE(notRun, 2u) << "keep `# not run` marks rare";
}

class ReadmeExample : public ::testing::TestWithParam<ReadmeCommand> {};

TEST_P(ReadmeExample, ExitsWithZero)
{
    const ReadmeCommand& example = GetParam();
    if (example.command.find("# not run") != std::string::npos)
        GTEST_SKIP() << "marked '# not run' in README.md:" << example.line;
    if (example.command.find("../shared/data") != std::string::npos)
        MOTIONCUTS_REQUIRE_SHARED(test::sharedDataDir());

    const fs::path dir = fs::temp_directory_path() / ("motioncuts-readme-" + std::to_string(example.line) + "-"
                                                      + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string command = example.command.substr(example.command.find(' '));
    command = replaceAll(command, "../shared/data", "'" + test::sharedDataDir().string() + "'");
    const std::string shell = "cd '" + dir.string() + "' && '" MOTIONCUTS_CLI_PATH "'" + command + " >stdout.txt 2>stderr.txt";
    const int status = std::system(shell.c_str());
    const int exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    EXPECT_EQ(exitCode, 0) << "README.md:" << example.line << ": " << example.command << "\nran: " << shell
                           << "\nstderr:\n" << test::readBytes(dir / "stderr.txt");
    fs::remove_all(dir);
}

std::string exampleName(const ::testing::TestParamInfo<ReadmeCommand>& info)
{
    std::string words = info.param.command.substr(info.param.command.find(' ') + 1);
    words = words.substr(0, words.find(' '));
    std::string name = "line" + std::to_string(info.param.line) + "_" + words;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Readme, ReadmeExample, ::testing::ValuesIn(readmeCommands()), exampleName);

} // namespace
} // namespace motioncuts
