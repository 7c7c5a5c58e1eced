// SPDX-License-Identifier: MIT
#pragma once

// Core value types that cross thread boundaries in queued signals. Registered here, in ui/,
// because core/ knows nothing of Qt.

#include "core/engine/segmentation_params.h"
#include "core/engine/segmentation_result.h"
#include "core/skeleton/clip.h"
#include "ui/workers/segmentation_output.h"

#include <QMetaType>

Q_DECLARE_METATYPE(motioncuts::SegmentationParams)
Q_DECLARE_METATYPE(motioncuts::SegmentationResult)
Q_DECLARE_METATYPE(motioncuts::SegmentationOutput)
Q_DECLARE_METATYPE(std::shared_ptr<const motioncuts::Clip>)

namespace motioncuts {

/// Registers the metatypes above; idempotent, call before any queued connection uses them.
void registerMetatypes();

} // namespace motioncuts
