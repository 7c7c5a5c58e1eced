// SPDX-License-Identifier: MIT
#include "core/library/library_behaviours.h"

#include "core/engine/segmentation_engine.h"
#include "core/eval/behaviour_splicer.h"
#include "core/eval/frame_accuracy.h"
#include "core/eval/splice_catalogue.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/io/clip_loader.h"
#include "core/io/demo_clip.h"
#include "core/io/ground_truth_reader.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <iostream>
#include <random>
#include <stdexcept>

namespace motioncuts {
namespace {

std::vector<int> cutsOf(const std::vector<CutSegment>& segments)
{
    std::vector<int> cuts;
    for (size_t s = 1; s < segments.size(); ++s)
        cuts.push_back(segments[s].firstFrame);
    return cuts;
}

TEST(LibraryBehaviours, OneClipGroupsExactlyAsBehaviourLabelsDoes)
{
    const auto clip = std::make_shared<const Clip>(makeDemoClip());
    const std::vector<int> cuts = cutsOf(demoGroundTruth());
    const SegmentationParams params;
    const auto labels = LibraryBehaviours::groupClips({clip}, {cuts}, params);
    SegmentationEngine engine(clip, SegmentationEngine::Caching::OneShot);
    const auto features = engine.features(params);
    std::vector<int> rows;
    for (int cut : cuts)
        rows.push_back(int(std::lower_bound(features->sourceRows.begin(), features->sourceRows.end(), cut - 1)
                           - features->sourceRows.begin()));
    ASSERT_EQ(labels.size(), 1u);
    EXPECT_EQ(labels[0], behaviourLabels(features->values, rows));
    // The demo's two walks (first and last) are one behaviour, the rest each their own.
    EXPECT_EQ(labels[0], (std::vector<int>{0, 1, 2, 3, 4, 0}));
}

TEST(LibraryBehaviours, ClipsOfOneSkeletonShareLabelsAndOthersGetTheirOwnRange)
{
    const Clip demo = makeDemoClip();
    const auto a = std::make_shared<const Clip>(demo);
    // The same motion again, and as a BVH (another joint layout: not comparable feature by feature).
    const auto b = std::make_shared<const Clip>(demo);
    test::TempDir dir;
    BvhWriter::write(dir.path() / "demo.bvh", demo, 0, demo.motion.frameCount() - 1);
    const auto c = std::make_shared<const Clip>(BvhReader::readFile((dir.path() / "demo.bvh").string()));
    const std::vector<int> cuts = cutsOf(demoGroundTruth());
    const auto labels = LibraryBehaviours::groupClips({a, c, b}, {cuts, cuts, cuts}, SegmentationParams{});
    ASSERT_EQ(labels.size(), 3u);
    EXPECT_EQ(labels[0], labels[2]); // identical clips: every segment with its twin
    EXPECT_EQ(labels[0], (std::vector<int>{0, 1, 2, 3, 4, 0}));
    const int firstOfBvh = *std::min_element(labels[1].begin(), labels[1].end());
    EXPECT_EQ(firstOfBvh, 5); // after the Acclaim layout's five behaviours
    EXPECT_NE(LibraryBehaviours::layoutOf(a->skeleton), LibraryBehaviours::layoutOf(c->skeleton));
}

TEST(LibraryBehaviours, RefusesBadCuts)
{
    const auto features = std::make_shared<const Eigen::MatrixXd>(Eigen::MatrixXd::Random(100, 3));
    auto clip = [&](std::vector<int> cuts, int firstRow = 0, int endRow = -1) {
        LibraryBehaviours::ClipSegments c;
        c.features = features;
        c.cuts = std::move(cuts);
        c.layout = "x";
        c.firstRow = firstRow;
        c.endRow = endRow;
        return c;
    };
    EXPECT_THROW(LibraryBehaviours::group({clip({0})}), std::invalid_argument);
    EXPECT_THROW(LibraryBehaviours::group({clip({50, 40})}), std::invalid_argument);
    EXPECT_THROW(LibraryBehaviours::group({clip({20}, 30, 60)}), std::invalid_argument); // before its rows
    EXPECT_THROW(LibraryBehaviours::group({clip({}, 30, 101)}), std::invalid_argument);
    LibraryBehaviours::ClipSegments none = clip({});
    none.features = nullptr;
    EXPECT_THROW(LibraryBehaviours::group({none}), std::invalid_argument);
    EXPECT_TRUE(LibraryBehaviours::group({}).empty());
    // Two clips sharing one matrix, each its rows.
    const auto labels = LibraryBehaviours::group({clip({20}, 0, 50), clip({70}, 50, 100)});
    ASSERT_EQ(labels.size(), 2u);
    EXPECT_EQ(labels[0].size(), 2u);
    EXPECT_EQ(labels[1].size(), 2u);
}

// Two CMU subject-86 trials with their human segmentation: 86_01 (walk, jump, walk, punch,
// walk, leg_kick, punch) and 86_09 (walk, look_around, clap, stand_and_clap, walk), grouped on
// the true cuts. Together, the walks of both trials can share labels; apart they cannot.
class Subject86Behaviours : public ::testing::Test {
protected:
    void SetUp() override
    {
        MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("cmu/86/86_09.amc"));
        const auto truths =
            GroundTruthReader::readTable(test::sharedFile("cmu/86/groundtruth/groundtruth_86_120fps.csv").string());
        auto truthOf = [&](const std::string& trial) {
            return *std::find_if(truths.begin(), truths.end(), [&](const GroundTruth& t) { return t.trial == trial; });
        };
        m_t1 = truthOf("86_01");
        m_t9 = truthOf("86_09");
        m_c1 = std::make_shared<const Clip>(loadClip(test::sharedFile("cmu/86/86_01.amc").string()));
        m_c9 = std::make_shared<const Clip>(loadClip(test::sharedFile("cmu/86/86_09.amc").string()));
        for (size_t s = 1; s < m_t1.segments.size(); ++s)
            m_cuts1.push_back(m_t1.segments[s].firstFrame);
        for (size_t s = 1; s < m_t9.segments.size(); ++s)
            m_cuts9.push_back(m_t9.segments[s].firstFrame);
        // Both trials as one timeline, so that one adjusted Rand index covers both.
        const int shift = m_c1->motion.frameCount();
        m_both = m_t1;
        for (GroundTruthSegment s : m_t9.segments) {
            s.firstFrame += shift;
            s.lastFrame += shift;
            m_both.segments.push_back(s);
        }
        m_both.frameCount = m_t1.frameCount + m_t9.frameCount;
        m_bothCuts = m_cuts1;
        m_bothCuts.push_back(shift + 1);
        for (int cut : m_cuts9)
            m_bothCuts.push_back(cut + shift);
    }

    static int distinct(const GroundTruth& t)
    {
        std::set<std::string> names;
        for (const auto& s : t.segments)
            names.insert(s.label);
        return int(names.size());
    }

    double ari(const std::vector<int>& labels1, const std::vector<int>& labels9) const
    {
        std::vector<int> labels = labels1;
        labels.insert(labels.end(), labels9.begin(), labels9.end());
        return adjustedRandIndex(m_bothCuts, labels, m_both);
    }

    // Labels of each trial grouped alone, the second's numbered after the first's.
    std::pair<std::vector<int>, std::vector<int>> apart(BehaviourLabelParams p1, BehaviourLabelParams p9) const
    {
        const auto alone1 = LibraryBehaviours::groupClips({m_c1}, {m_cuts1}, SegmentationParams{}, p1)[0];
        auto alone9 = LibraryBehaviours::groupClips({m_c9}, {m_cuts9}, SegmentationParams{}, p9)[0];
        const int offset = *std::max_element(alone1.begin(), alone1.end()) + 1;
        for (int& label : alone9)
            label += offset;
        return {alone1, alone9};
    }

    // Pairs of segments from different trials: (same behaviour and sharing a label, same
    // behaviour, different behaviour and sharing, different).
    std::array<int, 4> crossPairs(const std::vector<std::vector<int>>& labels) const
    {
        std::array<int, 4> counts{};
        for (size_t i = 0; i < m_t1.segments.size(); ++i)
            for (size_t j = 0; j < m_t9.segments.size(); ++j) {
                const bool same = m_t1.segments[i].label == m_t9.segments[j].label;
                const bool shared = labels[0][i] == labels[1][j];
                counts[same ? 1 : 3] += 1;
                counts[same ? 0 : 2] += shared;
            }
        return counts;
    }

    GroundTruth m_t1, m_t9, m_both;
    std::shared_ptr<const Clip> m_c1, m_c9;
    std::vector<int> m_cuts1, m_cuts9, m_bothCuts;
};

// Given how many behaviours there are (as evaluate does with the true K): 7 in the two
// trials together, 5 and 4 in each alone.
TEST_F(Subject86Behaviours, WithTheTrueCountWalksOfBothTrialsShareOneLabel)
{
    BehaviourLabelParams together, alone1, alone9;
    together.behaviours = distinct(m_both);
    alone1.behaviours = distinct(m_t1);
    alone9.behaviours = distinct(m_t9);
    ASSERT_EQ(together.behaviours, 7);
    const auto labels = LibraryBehaviours::groupClips({m_c1, m_c9}, {m_cuts1, m_cuts9}, SegmentationParams{}, together);
    const auto [apart1, apart9] = apart(alone1, alone9);
    const double ariTogether = ari(labels[0], labels[1]), ariApart = ari(apart1, apart9);
    const auto pairs = crossPairs(labels);
    std::cout << "86_01+86_09, true cuts, true count: ARI together " << ariTogether << ", apart " << ariApart
              << "; cross-trial pairs sharing a label: same behaviour " << pairs[0] << "/" << pairs[1]
              << ", different " << pairs[2] << "/" << pairs[3] << "\n";
    ASSERT_GT(pairs[1], 0);
    EXPECT_GT(double(pairs[0]) / pairs[1], double(pairs[2]) / pairs[3]);
    EXPECT_GT(ariTogether, ariApart);
    EXPECT_GT(ariTogether, 0.9);
}

// With the count chosen from the data (mergeThreshold 0.1, chosen on single-clip splices),
// the trials' walks stay apart: measured here so a change of criterion shows its effect.
TEST_F(Subject86Behaviours, WithTheCountFromTheDataTheGroupingStaysAboveChance)
{
    const auto labels = LibraryBehaviours::groupClips({m_c1, m_c9}, {m_cuts1, m_cuts9}, SegmentationParams{});
    const auto [apart1, apart9] = apart({}, {});
    const double ariTogether = ari(labels[0], labels[1]), ariApart = ari(apart1, apart9);
    const auto pairs = crossPairs(labels);
    std::cout << "86_01+86_09, true cuts, count from the data: ARI together " << ariTogether << ", apart " << ariApart
              << "; cross-trial pairs sharing a label: same behaviour " << pairs[0] << "/" << pairs[1]
              << ", different " << pairs[2] << "/" << pairs[3] << "\n";
    EXPECT_EQ(pairs[2], 0); // no two different behaviours of the two trials are merged
    EXPECT_GT(ariTogether, 0.5);
}

// Adjusted Rand index of `labels` (per clip, per true segment) over all clips as one timeline.
double timelineAri(const std::vector<GroundTruth>& truths, const std::vector<std::vector<int>>& labels)
{
    GroundTruth all;
    std::vector<int> cuts, flat;
    int shift = 0;
    for (size_t c = 0; c < truths.size(); ++c) {
        for (size_t s = 0; s < truths[c].segments.size(); ++s) {
            GroundTruthSegment segment = truths[c].segments[s];
            if (c + s > 0)
                cuts.push_back(segment.firstFrame + shift);
            segment.firstFrame += shift;
            segment.lastFrame += shift;
            all.segments.push_back(segment);
        }
        flat.insert(flat.end(), labels[c].begin(), labels[c].end());
        shift = all.segments.back().lastFrame;
    }
    all.frameCount = shift;
    return adjustedRandIndex(cuts, flat, all);
}

// Six seeded splices of single-behaviour Bandai takes (tests/benchmarks/splices/bandai.csv,
// ten behaviours, recurring), grouped on their true cuts: behaviours recur across splices,
// so grouping them together should beat grouping each splice alone.
TEST(LibraryBehavioursSplices, BandaiBehavioursRecurAcrossSplices)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("bandai/dataset-2"));
    BehaviourSpliceOptions options;
    options.recurrence = 0.3;
    const BehaviourSplicer splicer = BehaviourSplicer::fromCatalogue(
        SpliceCatalogue::read((test::testDataDir().parent_path() / "benchmarks/splices/bandai.csv").string(),
                              test::sharedDataDir().string()),
        options);
    std::mt19937 rng(13);
    std::vector<std::shared_ptr<const Clip>> clips;
    std::vector<GroundTruth> truths;
    std::vector<std::vector<int>> cuts;
    std::set<std::string> behaviours;
    for (int n = 0; n < 6; ++n) {
        BehaviourSplice splice = splicer.next(rng);
        std::vector<int> c;
        for (size_t s = 1; s < splice.truth.segments.size(); ++s)
            c.push_back(splice.truth.segments[s].firstFrame);
        for (const auto& segment : splice.truth.segments)
            behaviours.insert(segment.label);
        cuts.push_back(c);
        truths.push_back(splice.truth);
        clips.push_back(std::make_shared<const Clip>(std::move(splice.clip)));
    }
    for (const bool trueCount : {false, true}) {
        BehaviourLabelParams together;
        together.behaviours = trueCount ? int(behaviours.size()) : 0;
        const auto labels = LibraryBehaviours::groupClips(clips, cuts, SegmentationParams{}, together);
        std::vector<std::vector<int>> apart;
        int offset = 0;
        for (size_t c = 0; c < clips.size(); ++c) {
            BehaviourLabelParams alone;
            if (trueCount) {
                std::set<std::string> own;
                for (const auto& segment : truths[c].segments)
                    own.insert(segment.label);
                alone.behaviours = int(own.size());
            }
            auto l = LibraryBehaviours::groupClips({clips[c]}, {cuts[c]}, SegmentationParams{}, alone)[0];
            for (int& label : l)
                label += offset;
            offset = *std::max_element(l.begin(), l.end()) + 1;
            apart.push_back(l);
        }
        const double ariTogether = timelineAri(truths, labels), ariApart = timelineAri(truths, apart);
        std::cout << "6 Bandai splices (seed 13), true cuts, " << (trueCount ? "true count" : "count from the data")
                  << ": ARI together " << ariTogether << ", apart " << ariApart << "\n";
        EXPECT_GT(ariTogether, ariApart) << (trueCount ? "true count" : "count from the data");
    }
}

} // namespace
} // namespace motioncuts
