// SPDX-License-Identifier: MIT
#include "core/skeleton/channel.h"

#include <array>
#include <cctype>

namespace motioncuts {

namespace {
constexpr std::array<std::string_view, 7> kNames = {"tx", "ty", "tz", "rx", "ry", "rz", "l"};
}

std::optional<Channel> channelFromName(std::string_view name)
{
    for (size_t i = 0; i < kNames.size(); ++i) {
        const std::string_view candidate = kNames[i];
        if (candidate.size() != name.size())
            continue;
        bool same = true;
        for (size_t c = 0; c < name.size() && same; ++c)
            same = std::tolower(static_cast<unsigned char>(name[c])) == candidate[c];
        if (same)
            return static_cast<Channel>(i);
    }
    return std::nullopt;
}

std::string_view channelName(Channel channel) { return kNames[static_cast<size_t>(channel)]; }

} // namespace motioncuts
