// SPDX-License-Identifier: MIT
#include "json_report.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace motioncuts::cli {

void writeJsonReport(std::ostream& out, const nlohmann::ordered_json& report)
{
    out << report.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
}

} // namespace motioncuts::cli
