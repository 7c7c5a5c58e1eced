// SPDX-License-Identifier: MIT
#pragma once

// Synthetic feature sequences with behaviour changes at known frames, for the baselines.

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace motioncuts::test {

/// Frames at `fps`: segment s traces a 1 Hz circle in the plane of axes (2p, 2p+1) of a
/// 6-D space (p = patterns[s]), shifted by `shift` along axis 2p, with a weak 3 Hz harmonic
/// on axis 2p+2 (4 % of the energy: what a 2-D model leaves over, periodically) plus
/// Gaussian noise of standard deviation `noise`.
inline Eigen::MatrixXd plantedSequence(const std::vector<int>& lengths, const std::vector<int>& patterns, double noise,
                                       unsigned seed = 7, double shift = 1.5, double fps = 30.0)
{
    int total = 0;
    for (int length : lengths)
        total += length;
    Eigen::MatrixXd x(total, 6);
    std::mt19937 generator(seed);
    std::normal_distribution<double> gaussian(0.0, noise);
    int row = 0;
    for (size_t s = 0; s < lengths.size(); ++s) {
        const int a = 2 * patterns[s], b = a + 1;
        for (int i = 0; i < lengths[s]; ++i, ++row) {
            const double phase = 2.0 * std::numbers::pi * row / fps;
            for (int c = 0; c < 6; ++c)
                x(row, c) = gaussian(generator);
            x(row, a) += shift + std::cos(phase);
            x(row, b) += std::sin(phase);
            x(row, (a + 2) % 6) += 0.3 * std::sin(3.0 * phase);
        }
    }
    return x;
}

} // namespace motioncuts::test
