// SPDX-License-Identifier: MIT
#include "core/eval/behaviour_splicer.h"

#include "core/eval/splice_catalogue.h"
#include "core/io/clip_loader.h"
#include "core/io/parse_error.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace motioncuts {
namespace {

const std::filesystem::path kCatalogues = test::testDataDir().parent_path() / "benchmarks/splices";

BehaviourSplicer splicerOf(const std::string& name, BehaviourSpliceOptions options)
{
    return BehaviourSplicer::fromCatalogue(
        SpliceCatalogue::read((kCatalogues / (name + ".csv")).string(), test::sharedDataDir().string()), options);
}

TEST(BehaviourSplicer, RunsOfDifferentBehavioursWithCutsOnlyWhereTheBehaviourChanges)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("bandai/dataset-2"));
    BehaviourSpliceOptions options;
    options.recurrence = 0.5;
    const BehaviourSplicer splicer = splicerOf("bandai", options);
    EXPECT_EQ(splicer.clipCount(), 90);
    EXPECT_EQ(splicer.behaviourCount(), 10);
    std::mt19937 rng(5);
    int junctionsInside = 0, recurring = 0;
    for (int n = 0; n < 12; ++n) {
        const BehaviourSplice s = splicer.next(rng);
        const GroundTruth& t = s.truth;
        ASSERT_GE(t.segments.size(), 3u);
        ASSERT_LE(t.segments.size(), 6u);
        ASSERT_EQ(t.cuts.size() + 1, t.segments.size());
        EXPECT_EQ(t.segments.front().firstFrame, 1);
        EXPECT_EQ(t.segments.back().lastFrame, s.clip.motion.frameCount());
        std::set<std::string> seen;
        for (size_t i = 0; i < t.segments.size(); ++i) {
            const GroundTruthSegment& seg = t.segments[i];
            // Every run lasts at least the minimum (its first take has no blend taken off).
            EXPECT_GE(seg.lastFrame - seg.firstFrame + 1, int(options.minRunSeconds * 30) - 15) << t.trial;
            if (i > 0) {
                EXPECT_NE(seg.label, t.segments[i - 1].label) << t.trial;
                EXPECT_EQ(t.cuts[i - 1].frame, seg.firstFrame);
                EXPECT_EQ(t.segments[i - 1].lastFrame + 1, seg.firstFrame);
            }
            recurring += !seen.insert(seg.label).second;
        }
        junctionsInside += s.sameBehaviourJunctions;
    }
    // Bandai takes last 1.2-13.8 s: most 5 s runs need several, glued without a cut.
    EXPECT_GT(junctionsInside, 12);
    EXPECT_GT(recurring, 0);
}

TEST(BehaviourSplicer, SameSeedSameSplices)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("cmu/other/02"));
    const BehaviourSplicer splicer = splicerOf("cmu", {});
    EXPECT_EQ(splicer.behaviourCount(), 7);
    std::mt19937 a(3), b(3);
    for (int n = 0; n < 3; ++n) {
        const BehaviourSplice x = splicer.next(a), y = splicer.next(b);
        EXPECT_EQ(x.truth.trial, y.truth.trial);
        EXPECT_EQ(x.clip.motion.values, y.clip.motion.values);
        // No recurrence by default: every run its own behaviour.
        std::set<std::string> labels;
        for (const GroundTruthSegment& s : x.truth.segments)
            labels.insert(s.label);
        EXPECT_EQ(labels.size(), x.truth.segments.size()) << x.truth.trial;
    }
}

TEST(BehaviourSplicer, TooFewBehavioursCannotSplice)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("cmu/other/02"));
    std::vector<Clip> clips;
    for (const char* t : {"01", "02", "03"})
        clips.push_back(loadClip(test::sharedFile(std::string("cmu/other/02/02_") + t + ".amc").string()));
    const BehaviourSplicer splicer(clips, {"walk", "walk", "run"});
    EXPECT_FALSE(splicer.canSplice());
    std::mt19937 rng(1);
    EXPECT_THROW(splicer.next(rng), std::invalid_argument);
    EXPECT_THROW(BehaviourSplicer(clips, {"walk"}), std::invalid_argument);
}

TEST(SpliceCatalogue, BadRowsNameTheLine)
{
    const std::string root = test::testDataDir().string();
    auto message = [&](const std::string& text) {
        try {
            SpliceCatalogue::parse(text, "set.csv", root);
        } catch (const ParseError& e) {
            return std::to_string(e.line()) + ": " + e.message();
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("clip,skeleton,behaviour\n"), "1: expected the header clip,skeleton,behaviour,reason");
    EXPECT_EQ(message("clip,skeleton,behaviour,reason\n"), "1: no clips after the header");
    EXPECT_EQ(message("clip,skeleton,behaviour,reason\nbvh/none.bvh,,walk,x\n"),
              "2: no file " + (test::testDataDir() / "bvh/none.bvh").string() + "; expected a clip under the data root " + root);
    EXPECT_EQ(message("# a comment\nclip,skeleton,behaviour,reason\nbvh/x.bvh,,,why\n"),
              "3: missing behaviour; expected what the whole clip shows, e.g. walk");
    EXPECT_EQ(message("clip,skeleton,behaviour,reason\na,b\n"), "2: row has 2 fields; expected 4 (clip,skeleton,behaviour,reason)");
}

TEST(SpliceCatalogue, TheCommittedCataloguesListExistingClips)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("bandai/dataset-2"));
    for (const char* name : {"bandai", "cmu"}) {
        const SpliceCatalogue c = SpliceCatalogue::read((kCatalogues / (std::string(name) + ".csv")).string(), test::sharedDataDir().string());
        EXPECT_EQ(c.name, name);
        EXPECT_FALSE(c.clips.empty());
        for (const CatalogueClip& clip : c.clips)
            EXPECT_FALSE(clip.behaviour.empty()) << clip.motionPath;
    }
}

} // namespace
} // namespace motioncuts
