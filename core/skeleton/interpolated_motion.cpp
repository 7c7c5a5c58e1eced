// SPDX-License-Identifier: MIT
#include "core/skeleton/interpolated_motion.h"

#include "core/skeleton/forward_kinematics.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

constexpr double kPi = std::numbers::pi;

// One joint's three rotation channels, in the order they are applied (first applied first).
struct RotationTriple {
    std::array<int, 3> axis{};    // 0 = X, 1 = Y, 2 = Z
    std::array<int, 3> channel{}; // index into a motion row
};

std::vector<RotationTriple> rotationTriples(const Skeleton& skeleton, std::vector<bool>& inTriple)
{
    std::vector<RotationTriple> triples;
    inTriple.assign(size_t(skeleton.channelCount()), false);
    int offset = 0;
    for (const Joint& joint : skeleton.joints) {
        std::vector<std::pair<int, int>> dofs; // (axis, channel)
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const Channel ch = joint.channels[c];
            if (isRotation(ch))
                dofs.emplace_back(ch == Channel::RX ? 0 : ch == Channel::RY ? 1 : 2, offset + int(c));
        }
        offset += int(joint.channels.size());
        if (!joint.firstListedRotationFirst)
            std::reverse(dofs.begin(), dofs.end());
        if (dofs.size() != 3 || dofs[0].first == dofs[1].first || dofs[1].first == dofs[2].first
            || dofs[0].first == dofs[2].first)
            continue; // interpolated channel by channel
        RotationTriple t;
        for (int i = 0; i < 3; ++i) {
            t.axis[size_t(i)] = dofs[size_t(i)].first;
            t.channel[size_t(i)] = dofs[size_t(i)].second;
            inTriple[size_t(dofs[size_t(i)].second)] = true;
        }
        triples.push_back(t);
    }
    return triples;
}

glm::dmat3 compose(const RotationTriple& t, const std::array<double, 3>& radians)
{
    glm::dmat3 m(1.0);
    for (int i = 0; i < 3; ++i)
        m = ForwardKinematics::axisRotation(t.axis[size_t(i)], radians[size_t(i)]) * m;
    return m;
}

// `angle` plus the multiple of 2 pi that brings it nearest `reference`.
double nearest(double angle, double reference) { return angle + 2.0 * kPi * std::round((reference - angle) / (2.0 * kPi)); }

// Angles (radians, applied order) of M = R_a2(t2) R_a1(t1) R_a0(t0), the triple nearest
// `reference` among the two exact solutions and their 2 pi shifts.
std::array<double, 3> decompose(const RotationTriple& t, const glm::dmat3& m, const std::array<double, 3>& reference)
{
    // With p the last-applied axis, q the middle, r the first: M = R_p(a) R_q(b) R_r(g);
    // s = +1 for the cyclic orders (XYZ, YZX, ZXY), -1 for the others.
    //   M(p,r) = s sin b,  (M(q,r), M(r,r)) = cos b (-s sin a, cos a),
    //   (M(p,q), M(p,p)) = cos b (-s sin g, cos g).
    const int p = t.axis[2], q = t.axis[1], r = t.axis[0];
    const double s = ((q - p + 3) % 3 == 1) ? 1.0 : -1.0;
    auto at = [&](int row, int column) { return m[column][row]; }; // GLM is column-major
    const double b = std::asin(std::clamp(s * at(p, r), -1.0, 1.0));
    const double a = std::atan2(-s * at(q, r), at(r, r));
    const double g = std::atan2(-s * at(p, q), at(p, p));
    // The other solution: (a + pi, pi - b, g + pi).
    const std::array<std::array<double, 3>, 2> candidates{{{g, b, a}, {g + kPi, kPi - b, a + kPi}}};
    std::array<double, 3> best{};
    double bestDistance = INFINITY;
    for (const auto& c : candidates) {
        std::array<double, 3> shifted{};
        double distance = 0.0;
        for (size_t i = 0; i < 3; ++i) {
            shifted[i] = nearest(c[i], reference[i]);
            distance += std::abs(shifted[i] - reference[i]);
        }
        if (distance < bestDistance) {
            bestDistance = distance;
            best = shifted;
        }
    }
    return best;
}

} // namespace

Motion interpolatedMotion(const Skeleton& skeleton, const Motion& motion, int firstRow, int lastRow, double fps)
{
    if (firstRow < 0 || lastRow >= motion.frameCount() || firstRow > lastRow)
        throw std::invalid_argument("rows " + std::to_string(firstRow) + ".." + std::to_string(lastRow)
                                    + " are not a range inside the motion's " + std::to_string(motion.frameCount()) + " rows");
    if (!(fps > 0.0) || !std::isfinite(fps))
        throw std::invalid_argument("the export rate must be a positive number of frames per second");
    if (skeleton.channelCount() != motion.channelCount)
        throw std::invalid_argument("the motion has " + std::to_string(motion.channelCount) + " channels, the skeleton "
                                    + std::to_string(skeleton.channelCount()));
    std::vector<bool> inTriple;
    const std::vector<RotationTriple> triples = rotationTriples(skeleton, inTriple);
    const double toRadians = motion.anglesInDegrees ? kPi / 180.0 : 1.0;

    Motion out;
    out.firstFrame = 1;
    out.fps = fps;
    out.anglesInDegrees = motion.anglesInDegrees;
    out.channelCount = motion.channelCount;
    out.headerLines = motion.headerLines;
    const int count = lastRow - firstRow + 1;
    const double step = motion.fps / fps; // source rows per output frame
    const long frames = long(std::floor(double(count - 1) / step + 1e-9)) + 1;
    out.values.resize(size_t(frames) * size_t(motion.channelCount));
    for (long k = 0; k < frames; ++k) {
        const double u = std::min(double(k) * step, double(count - 1));
        const int i0 = std::min(int(std::floor(u)), count - 1);
        const int i1 = std::min(i0 + 1, count - 1);
        const double w = u - double(i0);
        const auto a = motion.frame(firstRow + i0), b = motion.frame(firstRow + i1);
        double* row = out.values.data() + size_t(k) * size_t(motion.channelCount);
        for (int c = 0; c < motion.channelCount; ++c)
            row[c] = a[size_t(c)] + w * (b[size_t(c)] - a[size_t(c)]);
        if (w == 0.0)
            continue; // exactly a source row: its values as they are
        for (const RotationTriple& t : triples) {
            std::array<double, 3> ra{}, rb{}, reference{};
            for (size_t i = 0; i < 3; ++i) {
                const size_t ch = size_t(t.channel[i]);
                ra[i] = a[ch] * toRadians;
                rb[i] = b[ch] * toRadians;
                reference[i] = row[ch] * toRadians;
            }
            const glm::dquat qa = glm::quat_cast(compose(t, ra)), qb = glm::quat_cast(compose(t, rb));
            const glm::dquat q = glm::slerp(qa, qb, w); // the shorter way round
            const std::array<double, 3> angles = decompose(t, glm::mat3_cast(q), reference);
            for (size_t i = 0; i < 3; ++i)
                row[size_t(t.channel[i])] = angles[i] / toRadians;
        }
    }
    return out;
}

} // namespace motioncuts
