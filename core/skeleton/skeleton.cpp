// SPDX-License-Identifier: MIT
#include "core/skeleton/skeleton.h"

#include <cctype>

namespace motioncuts {

namespace {
bool equalsIgnoringCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}
} // namespace

int Skeleton::findBone(std::string_view boneName) const
{
    for (size_t i = 0; i < bones.size(); ++i)
        if (equalsIgnoringCase(bones[i].name, boneName))
            return int(i);
    return -1;
}

int Skeleton::channelCount() const
{
    int count = 0;
    for (const Bone& bone : bones)
        count += int(bone.dofs.size());
    return count;
}

std::vector<int> Skeleton::channelOffsets() const
{
    std::vector<int> offsets;
    offsets.reserve(bones.size() + 1);
    int offset = 0;
    for (const Bone& bone : bones) {
        offsets.push_back(offset);
        offset += int(bone.dofs.size());
    }
    offsets.push_back(offset);
    return offsets;
}

} // namespace motioncuts
