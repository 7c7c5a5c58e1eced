// SPDX-License-Identifier: MIT
#include "core/segment/method.h"
#include "core/segment/segmentation.h"

#include <array>

namespace motioncuts {

namespace {
constexpr std::array<std::string_view, 5> kMethodNames = {"spectral", "exact", "pca", "ppca", "gmm"};
}

std::string_view methodName(Method method) { return kMethodNames[static_cast<size_t>(method)]; }

std::optional<Method> methodFromName(std::string_view name)
{
    for (size_t i = 0; i < kMethodNames.size(); ++i)
        if (kMethodNames[i] == name)
            return static_cast<Method>(i);
    return std::nullopt;
}

const char* statusName(SegmentationStatus status)
{
    switch (status) {
    case SegmentationStatus::Ok: return "ok";
    case SegmentationStatus::NotConverged: return "not-converged";
    case SegmentationStatus::Cancelled: return "cancelled";
    case SegmentationStatus::Degenerate: return "degenerate";
    }
    return "unknown";
}

} // namespace motioncuts
