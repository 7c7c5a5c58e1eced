// SPDX-License-Identifier: MIT
#include "core/eval/splice_catalogue.h"

#include "core/io/csv_reader.h"
#include "core/io/parse_error.h"
#include "core/io/text_file.h"
#include "core/io/text_scanner.h"

#include <array>
#include <filesystem>

namespace motioncuts {

SpliceCatalogue SpliceCatalogue::read(const std::string& path, const std::string& root)
{
    return parse(TextFile::read(path), path, root);
}

SpliceCatalogue SpliceCatalogue::parse(std::string_view text, const std::string& path, const std::string& root)
{
    static constexpr std::array<std::string_view, 4> kHeader = {"clip", "skeleton", "behaviour", "reason"};
    CsvReader csv(text, path);
    if (!csv.next())
        throw ParseError(path, 0, 0, "empty catalogue; expected the header clip,skeleton,behaviour,reason");
    if (csv.size() != kHeader.size())
        csv.fail("expected the header clip,skeleton,behaviour,reason");
    for (size_t i = 0; i < kHeader.size(); ++i)
        if (!equalsIgnoringCase(csv[i], kHeader[i]))
            csv.failAt(i, "header column " + std::to_string(i + 1) + " is " + TextScanner::quote(csv[i]) + "; expected "
                              + std::string(kHeader[i]));

    SpliceCatalogue catalogue;
    catalogue.name = std::filesystem::path(path).stem().string();
    const std::filesystem::path base(root);
    auto existing = [&](size_t field) {
        const std::filesystem::path file = base / std::string(csv[field]);
        if (!std::filesystem::is_regular_file(file))
            csv.failAt(field, "no file " + file.string() + "; expected a clip under the data root " + root);
        return file.string();
    };
    while (csv.next()) {
        if (csv.size() != kHeader.size())
            csv.fail("row has " + std::to_string(csv.size()) + " fields; expected 4 (clip,skeleton,behaviour,reason)");
        if (csv[0].empty())
            csv.failAt(0, "missing clip path");
        if (csv[2].empty())
            csv.failAt(2, "missing behaviour; expected what the whole clip shows, e.g. walk");
        CatalogueClip clip;
        clip.motionPath = existing(0);
        if (!csv[1].empty())
            clip.skeletonPath = existing(1);
        clip.behaviour = std::string(csv[2]);
        clip.line = csv.line();
        catalogue.clips.push_back(std::move(clip));
    }
    if (catalogue.clips.empty())
        throw ParseError(path, csv.line(), 0, "no clips after the header");
    return catalogue;
}

} // namespace motioncuts
