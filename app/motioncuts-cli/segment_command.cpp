// SPDX-License-Identifier: MIT
#include "command.h"

namespace motioncuts::cli {

int runSegment(const std::vector<std::string>&, std::ostream&)
{
    throw UsageError{"'segment' is not implemented yet"};
}

} // namespace motioncuts::cli
