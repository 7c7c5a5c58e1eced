// SPDX-License-Identifier: MIT
#include "command.h"

namespace motioncuts::cli {

int runExport(const std::vector<std::string>&, std::ostream&)
{
    throw UsageError{"'export' is not implemented yet"};
}

} // namespace motioncuts::cli
