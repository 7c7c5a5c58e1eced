// SPDX-License-Identifier: MIT
// `export-library FILE.mclib --out DIR [--format amc|bvh|both] [--template T] [--behaviours a,b]
//                 [--recentre] [--handles N] [--fps F] [--force]`: every segment (or those of
// chosen behaviours) of every clip of a library, as one all-or-nothing export with a manifest.
#include "export_library_command.h"

#include "terminal_progress.h"

#include "core/library/library_exporter.h"
#include "core/library/library_file.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>

namespace motioncuts::cli {

namespace {

// A behaviour named by its label number or its name in the library's table.
int behaviourLabel(const std::string& item, const LibraryState& state, const std::string& file)
{
    int label = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), label);
    if (ec == std::errc() && end == item.data() + item.size() && state.behaviours.count(label))
        return label;
    for (const auto& [id, name] : state.behaviours)
        if (name == item)
            return id;
    std::string known;
    for (const auto& [id, name] : state.behaviours)
        known += (known.empty() ? "" : ", ") + name + " (" + std::to_string(id) + ")";
    throw UsageError{"--behaviours: no behaviour '" + item + "' in " + file + "; it has "
                     + (known.empty() ? std::string("none") : known)};
}

} // namespace

int runExportLibrary(const ExportLibraryOptions& options, std::ostream& out, std::ostream& err)
{
    if (options.handles < 0)
        throw UsageError{"--handles must be 0 or more frames"};
    LibraryExportOptions exportOptions;
    exportOptions.outFolder = options.outFolder;
    exportOptions.format = options.format == "amc"    ? LibraryExportOptions::Format::Amc
                           : options.format == "bvh"  ? LibraryExportOptions::Format::Bvh
                           : options.format == "both" ? LibraryExportOptions::Format::Both
                                                      : LibraryExportOptions::Format::Source;
    exportOptions.nameTemplate = options.nameTemplate;
    try {
        LibraryExporter::fileStem(options.nameTemplate, "clip", 1, 1, "label", 1, 1);
    } catch (const std::invalid_argument& e) {
        throw UsageError{std::string("--template: ") + e.what()};
    }
    exportOptions.recentre = options.recentre;
    exportOptions.handleFrames = options.handles;
    exportOptions.fps = options.fps;
    exportOptions.overwrite = options.force;

    const LibraryState state = LibraryFile::read(options.libraryFile);
    if (!options.behaviours.empty()) {
        std::set<int> labels;
        for (const std::string& item : options.behaviours)
            labels.insert(behaviourLabel(item, state, options.libraryFile));
        exportOptions.behaviours = labels;
    }
    TerminalProgress progress("export-library", err, TerminalProgress::stderrIsTerminal());
    const std::vector<LibraryExportEntry> entries =
        LibraryExporter::exportLibrary(state, exportOptions, [&](double f) { return progress.update(f); });
    progress.finish();
    out << "exported " << entries.size() << (entries.size() == 1 ? " segment" : " segments") << " into "
        << options.outFolder << "; manifest " << (std::filesystem::path(options.outFolder) / "manifest.csv").string()
        << " and manifest.json\n";
    return ExitOk;
}

CommandAction addExportLibraryCommand(CLI::App& app)
{
    auto options = std::make_shared<ExportLibraryOptions>();
    CLI::App* command = app.add_subcommand(
        "export-library", "Write every segment of a library (or those of chosen behaviours) as AMC+ASF or BVH files, with "
                          "a manifest (CSV and JSON); all or nothing");
    command->add_option("library", options->libraryFile, "The library file (.mclib) that `library` wrote")->required();
    command->add_option("-o,--out", options->outFolder, "Output folder (created if missing)")->required();
    command->add_option("--format", options->format, "amc (with the ASF), bvh or both (default: each clip's own)")
        ->check(CLI::IsMember({"amc", "bvh", "both"}));
    command->add_option("--template", options->nameTemplate,
                        "File name of each segment: {clip}, {index}, {label}, {start}, {end}")
        ->capture_default_str();
    command->add_option("--behaviours", options->behaviours, "Only these behaviours: labels or names, comma-separated")
        ->delimiter(',');
    command->add_flag("--recentre", options->recentre,
                      "Move each segment so the root starts at the horizontal origin (height kept)");
    command->add_option("--handles", options->handles, "Frames of context before and after each segment (clamped)")
        ->check(CLI::NonNegativeNumber);
    command->add_option("--fps", options->fps, "Resample to this frame rate (linear positions, slerp rotations)")
        ->check(CLI::PositiveNumber);
    command->add_flag("--force", options->force, "Overwrite existing files");
    return [options](std::ostream& out, std::ostream& err) { return runExportLibrary(*options, out, err); };
}

} // namespace motioncuts::cli
