// SPDX-License-Identifier: MIT
// Tests app/motioncuts-cli/terminal_progress.cpp: one line redrawn in place, nothing when disabled.
#include "terminal_progress.h"

#include <gtest/gtest.h>

#include <sstream>

namespace motioncuts::cli {
namespace {

TEST(TerminalProgress, DisabledWritesNothingAtAll)
{
    std::ostringstream terminal, out;
    {
        TerminalProgress progress("segment", terminal, false);
        EXPECT_TRUE(progress.update(0.5));
        progress.message("wrote a.amc", out);
        progress.finish();
    }
    EXPECT_EQ(terminal.str(), "");
    EXPECT_EQ(out.str(), "wrote a.amc\n") << "messages still reach their stream";
}

TEST(TerminalProgress, RedrawsOneLineWithPercentageAndClearsIt)
{
    std::ostringstream terminal;
    TerminalProgress progress("batch", terminal, true);
    EXPECT_TRUE(progress.update(0.0));
    EXPECT_TRUE(progress.update(0.25));
    const std::string drawn = terminal.str();
    EXPECT_EQ(drawn.find('\n'), std::string::npos) << "a progress line never scrolls";
    EXPECT_EQ(drawn.rfind("\rbatch ", 0), 0u) << drawn;
    EXPECT_NE(drawn.find("\rbatch  25%  ETA "), std::string::npos) << drawn;
    // The same percentage again within a second is not redrawn.
    progress.update(0.251);
    EXPECT_EQ(terminal.str(), drawn);
    progress.finish();
    EXPECT_EQ(terminal.str(), drawn + "\r\033[K");
    progress.finish(); // nothing left to clear
    EXPECT_EQ(terminal.str(), drawn + "\r\033[K");
}

TEST(TerminalProgress, MessagesClearTheLineAndRedrawIt)
{
    std::ostringstream terminal;
    TerminalProgress progress("batch", terminal, true);
    progress.update(0.5);
    terminal.str("");
    progress.message("[1/2] ok a.amc", terminal);
    EXPECT_EQ(terminal.str().rfind("\r\033[K[1/2] ok a.amc\n\rbatch  50%", 0), 0u) << terminal.str();
}

TEST(TerminalProgress, OutOfRangeFractionsAreClamped)
{
    std::ostringstream terminal;
    TerminalProgress progress("x", terminal, true);
    progress.update(7.0);
    EXPECT_NE(terminal.str().find("100%"), std::string::npos) << terminal.str();
    progress.update(-1.0);
    EXPECT_NE(terminal.str().find("  0%"), std::string::npos) << terminal.str();
}

} // namespace
} // namespace motioncuts::cli
