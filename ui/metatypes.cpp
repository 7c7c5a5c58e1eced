// SPDX-License-Identifier: MIT
#include "ui/metatypes.h"

namespace motioncuts {

void registerMetatypes()
{
    qRegisterMetaType<SegmentationParams>();
    qRegisterMetaType<SegmentationResult>();
    qRegisterMetaType<SegmentationOutput>();
    qRegisterMetaType<std::shared_ptr<const Clip>>();
}

} // namespace motioncuts
