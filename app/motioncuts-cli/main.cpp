// SPDX-License-Identifier: MIT
// motioncuts-cli: inspect, segment, evaluate and export Acclaim ASF/AMC clips.
#include "command_line.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    motioncuts::cli::CommandLine commandLine;
    return commandLine.run(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
