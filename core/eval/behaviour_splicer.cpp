// SPDX-License-Identifier: MIT
#include "core/eval/behaviour_splicer.h"

#include "core/io/clip_loader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace motioncuts {

namespace {

/// Clips that SpliceBuilder can join: same skeleton layout, length unit, rate and angle unit.
std::string poolKey(const Clip& clip)
{
    std::string key = std::to_string(clip.motion.fps) + (clip.motion.anglesInDegrees ? "deg" : "rad")
        + std::to_string(clip.skeleton.metresPerUnit);
    for (const Joint& joint : clip.skeleton.joints)
        key += '|' + joint.name + ':' + std::to_string(joint.channels.size());
    return key;
}

/// Rows [first, first + count) of `clip`, renumbered from 1.
Clip excerpt(const Clip& clip, int first, int count)
{
    Clip out = clip;
    const size_t C = size_t(clip.motion.channelCount);
    out.motion.values.assign(clip.motion.values.begin() + std::ptrdiff_t(size_t(first) * C),
                             clip.motion.values.begin() + std::ptrdiff_t(size_t(first + count) * C));
    out.motion.firstFrame = 1;
    return out;
}

} // namespace

BehaviourSplicer::BehaviourSplicer(std::vector<Clip> clips, std::vector<std::string> behaviours, BehaviourSpliceOptions options)
    : m_options(options)
{
    if (clips.size() != behaviours.size())
        throw std::invalid_argument("BehaviourSplicer: one behaviour per clip");
    if (options.minBehaviours < 2 || options.maxBehaviours < options.minBehaviours)
        throw std::invalid_argument("BehaviourSplicer: need 2 <= minBehaviours <= maxBehaviours");
    if (!(options.recurrence >= 0.0 && options.recurrence <= 1.0))
        throw std::invalid_argument("BehaviourSplicer: recurrence is a probability");
    if (!(options.minRunSeconds > 0.0) || !(options.maxTakeSeconds > 2.0 * options.splice.crossFadeSeconds))
        throw std::invalid_argument("BehaviourSplicer: need minRunSeconds > 0 and maxTakeSeconds longer than two blends");
    std::map<std::string, size_t> poolOf;
    std::vector<std::map<std::string, size_t>> behaviourOf;
    for (size_t i = 0; i < clips.size(); ++i) {
        const int fade = int(std::lround(options.splice.crossFadeSeconds * clips[i].motion.fps));
        if (clips[i].motion.frameCount() <= 2 * fade + 1)
            continue;
        const auto [it, added] = poolOf.try_emplace(poolKey(clips[i]), m_pools.size());
        if (added) {
            m_pools.emplace_back();
            behaviourOf.emplace_back();
        }
        Pool& pool = m_pools[it->second];
        const auto [b, newBehaviour] = behaviourOf[it->second].try_emplace(behaviours[i], pool.behaviours.size());
        if (newBehaviour) {
            pool.behaviours.push_back(behaviours[i]);
            pool.takes.emplace_back();
        }
        pool.takes[b->second].push_back(m_clips.size());
        m_clips.push_back(std::move(clips[i]));
        m_behaviours.push_back(behaviours[i]);
    }
    for (size_t p = 0; p < m_pools.size(); ++p)
        if (int(m_pools[p].behaviours.size()) >= options.minBehaviours)
            m_eligiblePools.push_back(p);
}

BehaviourSplicer BehaviourSplicer::fromCatalogue(const SpliceCatalogue& catalogue, BehaviourSpliceOptions options)
{
    std::vector<Clip> clips;
    std::vector<std::string> behaviours;
    for (const CatalogueClip& entry : catalogue.clips) {
        ClipLoadOptions load;
        load.skeletonPath = entry.skeletonPath;
        clips.push_back(loadClip(entry.motionPath, load));
        behaviours.push_back(entry.behaviour);
    }
    return BehaviourSplicer(std::move(clips), std::move(behaviours), options);
}

int BehaviourSplicer::behaviourCount() const
{
    return int(std::set<std::string>(m_behaviours.begin(), m_behaviours.end()).size());
}

BehaviourSplice BehaviourSplicer::next(std::mt19937& rng) const
{
    if (m_eligiblePools.empty())
        throw std::invalid_argument("no skeleton has clips of " + std::to_string(m_options.minBehaviours)
                                    + " different behaviours to splice");
    const Pool& pool = m_pools[m_eligiblePools[std::uniform_int_distribution<size_t>(0, m_eligiblePools.size() - 1)(rng)]];
    const int available = int(pool.behaviours.size());
    const int count = std::uniform_int_distribution<int>(m_options.minBehaviours, std::min(m_options.maxBehaviours, available))(rng);
    std::vector<size_t> order(pool.behaviours.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);

    // The behaviour of every run: the next new one, or (recurrence) an earlier one that is not
    // the previous run's.
    std::vector<size_t> runBehaviour;
    size_t fresh = 0;
    std::bernoulli_distribution repeat(m_options.recurrence);
    for (int run = 0; run < count; ++run) {
        std::vector<size_t> earlier;
        for (size_t i = 0; i < fresh; ++i)
            if (run == 0 || order[i] != runBehaviour.back())
                earlier.push_back(order[i]);
        const bool again = !earlier.empty() && (fresh == order.size() || repeat(rng));
        runBehaviour.push_back(again ? earlier[std::uniform_int_distribution<size_t>(0, earlier.size() - 1)(rng)] : order[fresh++]);
    }

    std::vector<Clip> takes;
    std::vector<size_t> runOfTake;
    for (int run = 0; run < count; ++run) {
        std::vector<size_t> candidates = pool.takes[runBehaviour[size_t(run)]];
        std::shuffle(candidates.begin(), candidates.end(), rng);
        double seconds = 0.0;
        for (size_t t = 0; seconds < m_options.minRunSeconds; ++t) {
            const Clip& source = m_clips[candidates[t % candidates.size()]];
            const double fps = source.motion.fps;
            const int maxRows = int(std::lround(m_options.maxTakeSeconds * fps));
            const int rows = std::min(source.motion.frameCount(), maxRows);
            const int first = std::uniform_int_distribution<int>(0, source.motion.frameCount() - rows)(rng);
            // Every take after the first overlaps its predecessor by one blend.
            seconds += (rows - (t > 0 ? std::lround(m_options.splice.crossFadeSeconds * fps) : 0)) / fps;
            takes.push_back(rows == source.motion.frameCount() ? source : excerpt(source, first, rows));
            runOfTake.push_back(size_t(run));
        }
    }

    Splice splice = SpliceBuilder::build(takes, m_options.splice);
    BehaviourSplice out;
    out.clip = std::move(splice.clip);
    GroundTruth& truth = out.truth;
    truth.fps = out.clip.motion.fps;
    truth.frameCount = out.clip.motion.frameCount();
    truth.trial = "splice";
    int start = out.clip.motion.firstFrame;
    for (size_t t = 1; t <= takes.size(); ++t) {
        const bool end = t == takes.size();
        if (!end && runOfTake[t] == runOfTake[t - 1]) {
            ++out.sameBehaviourJunctions;
            continue;
        }
        const int next = end ? out.clip.motion.firstFrame + truth.frameCount : splice.cutFrames[t - 1];
        const std::string& behaviour = pool.behaviours[runBehaviour[runOfTake[t - 1]]];
        truth.trial += (truth.segments.empty() ? ":" : "+") + behaviour;
        truth.segments.push_back({start, next - 1, behaviour});
        if (!end)
            truth.cuts.push_back({next, next, next});
        start = next;
    }
    return out;
}

} // namespace motioncuts
