// SPDX-License-Identifier: MIT
// libFuzzer target: ground-truth tables and cut lists either give contiguous segments with
// cuts inside their windows, or raise ParseError.

#include "core/io/ground_truth_reader.h"
#include "core/io/parse_error.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {
void check(const motioncuts::GroundTruth& truth)
{
    if (truth.segments.empty() || truth.cuts.size() + 1 != truth.segments.size() || truth.frameCount < 1)
        std::abort();
    for (std::size_t i = 0; i < truth.segments.size(); ++i) {
        const auto& s = truth.segments[i];
        if (s.firstFrame > s.lastFrame)
            std::abort();
        if (i > 0) {
            const auto& cut = truth.cuts[i - 1];
            if (cut.frame != s.firstFrame || truth.segments[i - 1].lastFrame + 1 != s.firstFrame)
                std::abort();
            if (!(cut.windowFirst <= cut.frame && cut.frame <= cut.windowLast))
                std::abort();
        }
    }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        for (const auto& truth : motioncuts::GroundTruthReader::parseTable(text, "fuzz.txt"))
            check(truth);
    } catch (const motioncuts::ParseError&) {
    }
    try {
        check(motioncuts::GroundTruthReader::parse(text, "fuzz.txt", "86_01"));
    } catch (const motioncuts::ParseError&) {
    }
    return 0;
}
