// SPDX-License-Identifier: MIT
// libFuzzer target: AMC bytes read against tests/data/asf/minimal.asf (a bone without dofs,
// the "l" dof, 13 channels) either give a consistent Motion or raise ParseError.

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/parse_error.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {
const motioncuts::Skeleton& skeleton()
{
    static const motioncuts::Skeleton s = motioncuts::AsfReader::readFile(MOTIONCUTS_TEST_DATA_DIR "/asf/minimal.asf");
    return s;
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    skeleton();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const motioncuts::Motion motion = motioncuts::AmcReader::parse(text, skeleton(), "fuzz.amc");
        if (motion.channelCount != skeleton().channelCount() || motion.frameCount() < 1
            || motion.values.size() != std::size_t(motion.frameCount()) * std::size_t(motion.channelCount))
            std::abort();
        for (double v : motion.values)
            if (!std::isfinite(v) || std::abs(v) > 1e6)
                std::abort();
    } catch (const motioncuts::ParseError&) {
        // Expected for bad input.
    }
    return 0;
}
