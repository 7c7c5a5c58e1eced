// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace motioncuts {

/// One single-behaviour clip a benchmark may splice.
struct CatalogueClip {
    std::string motionPath;   ///< AMC or BVH file (resolved against the catalogue's root)
    std::string skeletonPath; ///< the ASF of an AMC clip; empty for BVH
    std::string behaviour;    ///< what the whole clip shows, e.g. "walk"; takes of one behaviour share it
    int line = 0;             ///< line of the catalogue that lists it
};

/// A list of single-behaviour clips, read from a CSV with the header
/// `clip,skeleton,behaviour,reason` (paths relative to a data root; `reason` says why the
/// clip holds one behaviour and is not used by the program).
struct SpliceCatalogue {
    std::string name; ///< the file's stem, e.g. "bandai"
    std::vector<CatalogueClip> clips;

    /// Throws ParseError naming the file and line for a bad header, a missing field or a
    /// listed file that does not exist under `root`.
    static SpliceCatalogue read(const std::string& path, const std::string& root);
    static SpliceCatalogue parse(std::string_view text, const std::string& path, const std::string& root);
};

} // namespace motioncuts
