// SPDX-License-Identifier: MIT
#pragma once

// Access to the real CMU clips in the MOTIONCUTS_SHARED_DATA folder. Without that folder a
// test skips, saying why; under CI=true a missing folder is a failure, not a skip.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace motioncuts::test {

inline std::filesystem::path sharedDataDir() { return MOTIONCUTS_SHARED_DATA_DIR; }
inline std::filesystem::path testDataDir() { return MOTIONCUTS_TEST_DATA_DIR; }
inline std::filesystem::path demoDataDir() { return MOTIONCUTS_DEMO_DATA_DIR; }

/// Path of a file under the shared data folder, e.g. sharedFile("cmu/86/86_01.amc").
inline std::filesystem::path sharedFile(std::string_view relative) { return sharedDataDir() / relative; }

inline bool runningInCi()
{
    const char* ci = std::getenv("CI");
    return ci && std::string_view(ci) == "true";
}

} // namespace motioncuts::test

/// Skips (or fails under CI=true) the current test when `path` does not exist.
#define MOTIONCUTS_REQUIRE_SHARED(requiredPath_)                                                              \
    do {                                                                                             \
        const std::filesystem::path mcRequired_ = (requiredPath_);                                          \
        if (!std::filesystem::exists(mcRequired_)) {                                                 \
            if (::motioncuts::test::runningInCi())                                                   \
                FAIL() << "CI=true but the shared CMU data is missing: " << mcRequired_              \
                       << " (set -DMOTIONCUTS_SHARED_DATA=...)";                                     \
            GTEST_SKIP() << "shared CMU data not found at " << mcRequired_                           \
                         << "; set -DMOTIONCUTS_SHARED_DATA=/path/to/shared/data to run this test";  \
        }                                                                                            \
    } while (false)
