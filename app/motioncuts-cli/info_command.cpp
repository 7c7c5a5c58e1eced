// SPDX-License-Identifier: MIT
#include "command.h"

namespace motioncuts::cli {

int runInfo(const std::vector<std::string>&, std::ostream&)
{
    throw UsageError{"'info' is not implemented yet"};
}

} // namespace motioncuts::cli
