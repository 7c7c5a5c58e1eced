// SPDX-License-Identifier: MIT
#include "core/library/clip_library.h"

#include "core/io/clip_loader.h"
#include "core/io/text_scanner.h"

#include <algorithm>
#include <stdexcept>
#include <system_error>

namespace motioncuts {

namespace fs = std::filesystem;

ClipLibrary ClipLibrary::scan(const fs::path& folder)
{
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw std::runtime_error(folder.string() + ": not a folder");
    ClipLibrary library;
    library.m_folder = folder;
    fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
    if (ec)
        throw std::runtime_error(folder.string() + ": cannot read the folder (" + ec.message() + ")");
    // Errors while walking (a subfolder removed or unreadable midway) skip that entry rather
    // than ending the scan: increment(ec) instead of ++, which would throw.
    for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
        if (ec) {
            ec.clear();
            continue;
        }
        const fs::path& path = it->path();
        const std::string extension = path.extension().string();
        const bool amc = equalsIgnoringCase(extension, ".amc"), bvh = equalsIgnoringCase(extension, ".bvh");
        std::error_code fileError;
        if (!(amc || bvh) || !it->is_regular_file(fileError))
            continue;
        LibraryClip clip;
        clip.relativePath = path.lexically_relative(folder).generic_string();
        clip.absolutePath = path;
        clip.format = bvh ? ClipFormat::Bvh : ClipFormat::Acclaim;
        if (amc) {
            clip.skeletonPath = findAsfFor(path.string());
            if (clip.skeletonPath.empty())
                clip.error = "no ASF found beside " + path.string();
        }
        library.m_clips.push_back(std::move(clip));
    }
    std::sort(library.m_clips.begin(), library.m_clips.end(),
        [](const LibraryClip& a, const LibraryClip& b) { return a.absolutePath < b.absolutePath; });
    return library;
}

} // namespace motioncuts
