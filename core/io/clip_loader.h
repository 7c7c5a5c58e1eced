// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/amc_reader.h"
#include "core/skeleton/clip.h"

#include <string>

namespace motioncuts {

/// The ASF that belongs to `amcPath`: "dir/86_01.amc" -> "dir/86.asf" (the subject's prefix
/// before the first '_', extension matched case-insensitively) when it exists; otherwise the
/// only .asf in the same folder; "" when there is none, or several and none matches.
std::string findAsfFor(const std::string& amcPath);

/// Reads `amcPath` with its skeleton (`asfPath`, or findAsfFor(amcPath) when empty).
/// Throws ParseError for any problem in either file, including
/// "no ASF found beside <amcPath>; pass --asf".
Clip loadClip(const std::string& amcPath, const std::string& asfPath = "", const AmcReadOptions& options = {});

} // namespace motioncuts
