// SPDX-License-Identifier: MIT
#include "command.h"

namespace motioncuts::cli {

int runMakeDemo(const std::vector<std::string>&, std::ostream&)
{
    throw UsageError{"'make_demo' is not implemented yet"};
}

} // namespace motioncuts::cli
