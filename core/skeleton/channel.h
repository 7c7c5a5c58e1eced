// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>

namespace motioncuts {

/// One degree of freedom of an Acclaim bone or of the root.
/// Translations are in file length units; rotations in the AMC file's angle unit;
/// `Length` is the Acclaim "l" dof (bone stretch, file length units).
enum class Channel { TX, TY, TZ, RX, RY, RZ, Length };

/// "tx", "RX", "l" ... (case-insensitive) to a channel; nullopt when the name is unknown.
std::optional<Channel> channelFromName(std::string_view name);

/// Canonical lower-case name as written in ASF files ("tx", "rx", "l").
std::string_view channelName(Channel channel);

constexpr bool isRotation(Channel c) { return c == Channel::RX || c == Channel::RY || c == Channel::RZ; }
constexpr bool isTranslation(Channel c) { return c == Channel::TX || c == Channel::TY || c == Channel::TZ; }

} // namespace motioncuts
