// SPDX-License-Identifier: MIT
#include "core/skeleton/resampled_motion.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace motioncuts {

Motion resampledMotion(const Motion& motion, int firstRow, int lastRow, double fps)
{
    if (firstRow < 0 || lastRow >= motion.frameCount() || firstRow > lastRow)
        throw std::invalid_argument("rows " + std::to_string(firstRow) + ".." + std::to_string(lastRow)
                                    + " are not a range inside the motion's " + std::to_string(motion.frameCount()) + " rows");
    if (!(fps > 0.0) || !std::isfinite(fps))
        throw std::invalid_argument("the export rate must be a positive number of frames per second");
    if (fps > motion.fps * (1.0 + 1e-9))
        throw std::invalid_argument("cannot resample " + std::to_string(motion.fps) + " fps up to " + std::to_string(fps)
                                    + " fps: only lower rates are made (by keeping every n-th frame)");
    Motion out;
    out.firstFrame = 1;
    out.fps = fps;
    out.anglesInDegrees = motion.anglesInDegrees;
    out.channelCount = motion.channelCount;
    out.headerLines = motion.headerLines;
    const double step = motion.fps / fps;
    const int count = lastRow - firstRow + 1;
    for (long k = 0;; ++k) {
        const long row = std::lround(double(k) * step);
        if (row >= count)
            break;
        const auto frame = motion.frame(firstRow + int(row));
        out.values.insert(out.values.end(), frame.begin(), frame.end());
    }
    return out;
}

} // namespace motioncuts
