// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

namespace motioncuts {

/// Where segments are exported: the folder of the last export (kept in the settings), and
/// before any export a new "<clip>_segments" folder in the user's documents, never the
/// clip's own folder (shared capture data is often read-only, and a user expects their files
/// among their documents).
class ExportFolder {
public:
    /// `clipName` is the clip's stem, e.g. "86_01".
    static QString suggestion(const QString& clipName);
    static void remember(const QString& folder);
};

} // namespace motioncuts
