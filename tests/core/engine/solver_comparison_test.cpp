// SPDX-License-Identifier: MIT
// The exact DP is the global optimum among contiguous partitions, so on every real clip its
// Ncut can be no worse than that of the spectral method's contiguous segments (compared at
// the spectral answer's own number of segments and minimum duration).
#include "core/engine/segmentation_engine.h"
#include "core/io/clip_loader.h"
#include "core/segment/exact_ncut.h"
#include "core/segment/ncut_value.h"
#include "core/segment/spectral_ncut.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace motioncuts {
namespace {

std::vector<std::filesystem::path> everySharedClip()
{
    std::vector<std::filesystem::path> clips;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(test::sharedFile("cmu")))
        if (entry.is_regular_file() && entry.path().extension() == ".amc")
            clips.push_back(entry.path());
    std::sort(clips.begin(), clips.end());
    return clips;
}

TEST(SolverComparison, ExactIsNeverWorseThanSpectralOnEverySharedClip)
{
    const std::filesystem::path path = test::sharedFile("cmu");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const auto clips = everySharedClip();
    ASSERT_GE(clips.size(), 60u) << "expected the ~69 CMU clips under " << path;
    for (const auto& amc : clips) {
        SCOPED_TRACE(amc.filename().string());
        SegmentationEngine engine(std::make_shared<const Clip>(loadClip(amc.string())));
        SegmentationParams params;
        params.featureSet = FeatureSet::RootDistances; // the paper's graph; the cheapest to build
        params.sigmaFrames = 90.0;
        const auto W = engine.graph(params);
        const int minimum = std::max(1, int(std::lround(params.minSegmentSeconds * params.workingFps)));
        const int k = std::min(5, W->size() / minimum);
        SpectralNcutParams spectralParams;
        spectralParams.minSegmentFrames = minimum;
        const Segmentation spectral = SpectralNcut::segment(*W, k, spectralParams);
        ASSERT_NE(spectral.status, SegmentationStatus::Cancelled);
        const double spectralNcut = contiguousNcutValue(*W, spectral.cuts);
        ExactNcutParams exactParams;
        exactParams.minSegmentFrames = minimum;
        const int segments = int(spectral.cuts.size()) + 1;
        const ExactNcutSolution exact = ExactNcut::solve(*W, segments, exactParams);
        EXPECT_LE(exact.optimalNcutPerK.back(), spectralNcut + 1e-9) << segments << " segments";
        EXPECT_NEAR(contiguousNcutValue(*W, exact.segmentation.cuts), exact.optimalNcutPerK.back(), 1e-6);
    }
}

} // namespace
} // namespace motioncuts
