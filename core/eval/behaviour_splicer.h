// SPDX-License-Identifier: MIT
#pragma once

#include "core/eval/splice_builder.h"
#include "core/eval/splice_catalogue.h"
#include "core/io/ground_truth.h"
#include "core/skeleton/clip.h"

#include <random>
#include <string>
#include <vector>

namespace motioncuts {

/// How behaviour splices are drawn.
struct BehaviourSpliceOptions {
    int minBehaviours = 3;        ///< behaviours per splice, drawn uniformly in [min, max]
    int maxBehaviours = 6;
    /// Chance that a run repeats an earlier behaviour (never the one just before), as in real
    /// takes (walk, jump, walk): labels must then group the runs of one behaviour.
    double recurrence = 0.0;
    double minRunSeconds = 5.0;   ///< takes of one behaviour are glued until their run lasts this long
    double maxTakeSeconds = 12.0; ///< a longer take contributes a random excerpt this long
    SpliceOptions splice;         ///< blend and alignment at every junction
};

/// A splice of runs of different behaviours; each run glues one or more takes of its behaviour.
struct BehaviourSplice {
    Clip clip;
    /// One segment per run, labelled with its behaviour; cuts only where the behaviour changes.
    /// A cut at a junction between two takes of one behaviour is a false positive.
    GroundTruth truth;
    int sameBehaviourJunctions = 0; ///< junctions inside runs (no cut expected there)
};

/// Draws seeded splices of [minBehaviours, maxBehaviours] runs from clips that each hold one behaviour (SpliceCatalogue). Clips are
/// spliced only with clips of the same skeleton, rate and channel layout (a "pool"); a splice
/// comes from one pool with at least minBehaviours behaviours. Neighbouring runs always differ
/// in behaviour; without recurrence every run of a splice has its own.
class BehaviourSplicer {
public:
    /// `behaviours[i]` names what `clips[i]` shows. Clips too short for the blend are left out.
    BehaviourSplicer(std::vector<Clip> clips, std::vector<std::string> behaviours, BehaviourSpliceOptions options = {});
    /// Reads every clip a catalogue lists (throws the readers' ParseError).
    static BehaviourSplicer fromCatalogue(const SpliceCatalogue& catalogue, BehaviourSpliceOptions options = {});

    /// False when no pool has enough behaviours; next() then throws std::invalid_argument.
    bool canSplice() const { return !m_eligiblePools.empty(); }
    int clipCount() const { return int(m_clips.size()); }
    int behaviourCount() const; ///< distinct behaviours over all pools

    BehaviourSplice next(std::mt19937& rng) const;

private:
    struct Pool {
        std::vector<std::string> behaviours;
        std::vector<std::vector<size_t>> takes; ///< per behaviour: indices into m_clips
    };

    std::vector<Clip> m_clips;
    std::vector<std::string> m_behaviours;
    BehaviourSpliceOptions m_options;
    std::vector<Pool> m_pools;
    std::vector<size_t> m_eligiblePools;
};

} // namespace motioncuts
