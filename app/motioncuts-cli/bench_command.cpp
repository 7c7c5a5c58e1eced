// SPDX-License-Identifier: MIT
#include "command.h"

namespace motioncuts::cli {

int runBench(const std::vector<std::string>&, std::ostream&)
{
    throw UsageError{"'bench' is not implemented yet"};
}

} // namespace motioncuts::cli
