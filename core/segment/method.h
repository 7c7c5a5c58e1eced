// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>

namespace motioncuts {

/// Segmentation methods MotionCuts offers.
enum class Method {
    Spectral, ///< the paper: K eigenvectors of the normalized Laplacian, Yu-Shi discretisation
    Exact,    ///< globally optimal contiguous K-way Ncut by dynamic programming
    Pca,      ///< Barbic et al. 2004, PCA online
    Ppca,     ///< Barbic et al. 2004, probabilistic PCA online
    Gmm,      ///< Barbic et al. 2004, GMM offline
};

std::string_view methodName(Method method); ///< "spectral", "exact", "pca", "ppca", "gmm"
std::optional<Method> methodFromName(std::string_view name);

} // namespace motioncuts
