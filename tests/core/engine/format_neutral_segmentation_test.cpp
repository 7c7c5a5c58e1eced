// SPDX-License-Identifier: MIT
// The format-neutral clip model: segmentation reads only the neutral skeleton, and the model
// change keeps the cuts and Ncut measured before it on the CMU trials and the demo.
#include "core/engine/segmentation_engine.h"
#include "core/io/clip_loader.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace motioncuts {
namespace {

struct Pinned {
    std::string clip; ///< under the shared data folder, or "demo"
    double sigma;     ///< 0: the default
    int k;
    std::vector<int> cuts;
    double ncut;
};

/// Measured with the Acclaim-shaped model (commit 329cbb9), `motioncuts-cli segment` defaults:
/// windowed features, exact Ncut, refined, 30 fps working rate.
const Pinned kPinned[] = {
    {"cmu/86/86_01.amc", 0, 7, {565, 1145, 1957, 2505, 3293, 4113}, 3.187872163508556},
    {"cmu/86/86_09.amc", 0, 7, {677, 1349, 2133, 2929, 3629, 4209}, 3.2887719651517577},
    {"cmu/86/86_09.amc", 450, 5, {1049, 2133, 2933, 3669}, 2.9223015160861547},
    {"demo", 0, 6, {773, 1553, 2297, 3061, 3553}, 2.5210804782220615},
};

std::shared_ptr<const Clip> open(const std::string& name)
{
    if (name == "demo")
        return std::make_shared<const Clip>(loadClip((test::demoDataDir() / "demo.amc").string()));
    return std::make_shared<const Clip>(loadClip(test::sharedFile(name).string()));
}

SegmentationParams paramsFor(double sigma, int k)
{
    SegmentationParams params;
    if (sigma > 0)
        params.sigmaFrames = sigma;
    params.k = k;
    return params;
}

class PinnedCuts : public ::testing::TestWithParam<Pinned> {};

TEST_P(PinnedCuts, TheModelChangeKeepsCutsAndNcut)
{
    const Pinned& pinned = GetParam();
    if (pinned.clip != "demo")
        MOTIONCUTS_REQUIRE_SHARED(test::sharedFile(pinned.clip));
    SegmentationEngine engine(open(pinned.clip));
    const SegmentationResult result = engine.run(paramsFor(pinned.sigma, pinned.k));
    EXPECT_EQ(result.cuts, pinned.cuts);
    // Float GEMMs of other vector widths (the native build) round differently.
    EXPECT_NEAR(result.ncutValue, pinned.ncut, 1e-6 * pinned.ncut);
}

INSTANTIATE_TEST_SUITE_P(AcclaimClips, PinnedCuts, ::testing::ValuesIn(kPinned));

} // namespace
} // namespace motioncuts
