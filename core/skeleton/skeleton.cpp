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

int Skeleton::findJoint(std::string_view jointName) const
{
    for (size_t i = 0; i < joints.size(); ++i)
        if (equalsIgnoringCase(joints[i].name, jointName))
            return int(i);
    return -1;
}

int Skeleton::channelCount() const
{
    int count = 0;
    for (const Joint& joint : joints)
        count += int(joint.channels.size());
    return count;
}

std::vector<int> Skeleton::channelOffsets() const
{
    std::vector<int> offsets;
    offsets.reserve(joints.size() + 1);
    int offset = 0;
    for (const Joint& joint : joints) {
        offsets.push_back(offset);
        offset += int(joint.channels.size());
    }
    offsets.push_back(offset);
    return offsets;
}

bool Skeleton::isRootChain(int joint) const
{
    for (int j = rootJoint; j >= 0 && size_t(j) < joints.size(); j = joints[size_t(j)].parent)
        if (j == joint)
            return true;
    return false;
}

int Skeleton::endSiteCount() const
{
    int count = 0;
    for (const Joint& joint : joints)
        count += joint.endSite ? 1 : 0;
    return count;
}

} // namespace motioncuts
