// SPDX-License-Identifier: MIT
#include "command.h"

namespace motioncuts::cli {

int runEvaluate(const std::vector<std::string>&, std::ostream&)
{
    throw UsageError{"'evaluate' is not implemented yet"};
}

} // namespace motioncuts::cli
