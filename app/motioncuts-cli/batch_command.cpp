// SPDX-License-Identifier: MIT
#include "command.h"

namespace motioncuts::cli {

int runBatch(const std::vector<std::string>&, std::ostream&)
{
    throw UsageError{"'batch' is not implemented yet"};
}

} // namespace motioncuts::cli
