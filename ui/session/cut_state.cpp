// SPDX-License-Identifier: MIT
#include "ui/session/cut_state.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

void requireSegment(const CutState& state, int segment, const char* what)
{
    if (segment < 0 || segment >= state.segmentCount())
        throw std::invalid_argument(std::string(what) + ": no segment " + std::to_string(segment));
}

void requireCut(const CutState& state, int cutIndex, const char* what)
{
    if (cutIndex < 0 || cutIndex >= int(state.cuts.size()))
        throw std::invalid_argument(std::string(what) + ": no cut " + std::to_string(cutIndex));
}

} // namespace

int CutState::segmentAt(int frame) const
{
    return int(std::upper_bound(cuts.begin(), cuts.end(), frame) - cuts.begin());
}

int CutState::labelOf(int segment) const
{
    return segment >= 0 && segment < int(labels.size()) ? labels[size_t(segment)] : 0;
}

CutState CutState::withCut(int frame) const
{
    if (std::binary_search(cuts.begin(), cuts.end(), frame))
        throw std::invalid_argument("CutState::withCut: there is a cut at frame " + std::to_string(frame));
    CutState state = *this;
    const int segment = segmentAt(frame);
    state.cuts.insert(state.cuts.begin() + segment, frame);
    state.labels.insert(state.labels.begin() + std::min(segment, int(state.labels.size())), labelOf(segment));
    state.names.insert(segment, names.value(segment));
    return state;
}

CutState CutState::withoutCut(int cutIndex) const
{
    requireCut(*this, cutIndex, "CutState::withoutCut");
    return merged(cutIndex, cutIndex + 1);
}

CutState CutState::withCutMoved(int cutIndex, int frame) const
{
    requireCut(*this, cutIndex, "CutState::withCutMoved");
    const bool afterPrevious = cutIndex == 0 || frame > cuts[size_t(cutIndex - 1)];
    const bool beforeNext = cutIndex + 1 == int(cuts.size()) || frame < cuts[size_t(cutIndex + 1)];
    if (!afterPrevious || !beforeNext)
        throw std::invalid_argument("CutState::withCutMoved: frame " + std::to_string(frame) + " is not between the neighbouring cuts");
    CutState state = *this;
    state.cuts[size_t(cutIndex)] = frame;
    return state;
}

CutState CutState::merged(int firstSegment, int lastSegment) const
{
    requireSegment(*this, firstSegment, "CutState::merged");
    requireSegment(*this, lastSegment, "CutState::merged");
    if (lastSegment <= firstSegment)
        throw std::invalid_argument("CutState::merged: need at least two segments");
    // Removing cuts firstSegment..lastSegment-1 joins the range into segment firstSegment.
    CutState state = *this;
    state.cuts.erase(state.cuts.begin() + firstSegment, state.cuts.begin() + lastSegment);
    const int labelEnd = std::min(lastSegment + 1, int(state.labels.size()));
    if (firstSegment + 1 < labelEnd)
        state.labels.erase(state.labels.begin() + firstSegment + 1, state.labels.begin() + labelEnd);
    for (int i = firstSegment + 1; i <= lastSegment && firstSegment + 1 < state.names.size(); ++i)
        state.names.removeAt(firstSegment + 1);
    return state;
}

CutState CutState::renamed(int segment, const QString& name) const
{
    requireSegment(*this, segment, "CutState::renamed");
    CutState state = *this;
    while (state.names.size() < segmentCount())
        state.names.append(QString());
    const int label = labelOf(segment);
    for (int s = 0; s < segmentCount(); ++s)
        if (s == segment || labelOf(s) == label)
            state.names[s] = name;
    return state;
}

int CutState::segmentsLabelled(int label) const
{
    int count = 0;
    for (int s = 0; s < segmentCount(); ++s)
        count += labelOf(s) == label;
    return count;
}

} // namespace motioncuts
