// SPDX-License-Identifier: MIT
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <iosfwd>

namespace motioncuts::cli {

/// Writes `report` as indented JSON and a newline. Bytes that are not UTF-8 (names, paths)
/// become U+FFFD, so the output is always valid JSON.
void writeJsonReport(std::ostream& out, const nlohmann::ordered_json& report);

} // namespace motioncuts::cli
