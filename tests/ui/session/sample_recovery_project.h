// SPDX-License-Identifier: MIT
#pragma once

// The session the recovery tests and their helper process save: every ProjectFile field set
// away from its default, so a round trip that drops one is caught.

#include "ui/session/project_file.h"

namespace motioncuts::test {

inline ProjectFile sampleRecoveryProject(int k = 4)
{
    ProjectFile project;
    project.clipPath = QStringLiteral("/clips/86_01 walk, jump.amc");
    project.skeletonPath = QStringLiteral("/clips/86.asf");
    project.params.method = Method::Spectral;
    project.params.featureSet = FeatureSet::Quaternions;
    project.params.k = k;
    project.params.sigmaFrames = 7.5;
    project.params.workingFps = 60.0;
    project.params.autoK = true;
    project.params.autoSigma = true;
    project.params.refineCuts = false;
    project.params.minSegmentSeconds = 0.75;
    project.params.featureWindowSeconds = 0.5;
    project.cuts.cuts = { 120, 305, 611 };
    project.cuts.labels = { 0, 2, 1, 0 };
    project.cuts.names
        = { QStringLiteral("walk"), QStringLiteral("jump"), QStringLiteral("kick"), QStringLiteral("Gehen ü") };
    project.handEdited = true;
    project.groundTruthPath = QStringLiteral("/clips/86_01.truth.csv");
    project.toleranceSeconds = 0.5;
    return project;
}

} // namespace motioncuts::test
