// SPDX-License-Identifier: MIT
// motioncuts-cli make-demo --out DIR [--force]: writes the generated demo clip.
#include "make_demo_command.h"

#include "core/io/amc_writer.h"
#include "core/io/asf_writer.h"
#include "core/io/cuts_writer.h"
#include "core/io/demo_clip.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>

namespace motioncuts::cli {

int runMakeDemo(const MakeDemoOptions& makeDemo, std::ostream& out)
{
    namespace fs = std::filesystem;
    const fs::path folder = makeDemo.outFolder;
    const WriteOptions options{makeDemo.force};
    const fs::path asf = folder / "demo.asf";
    const fs::path amc = folder / "demo.amc";
    const fs::path truth = folder / "demo_groundtruth.csv";
    // Check all three first so a refused run writes nothing at all.
    if (!options.overwrite)
        for (const fs::path& path : {asf, amc, truth})
            if (fs::exists(path))
                throw std::runtime_error(path.string() + " exists; pass --force to overwrite");
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw std::runtime_error("cannot create output folder '" + folder.string() + "': " + ec.message());

    const Clip clip = makeDemoClip();
    AsfWriter::write(asf, clip.skeleton, options);
    AmcWriter::write(amc, clip, 0, clip.motion.frameCount() - 1, options);
    writeCutsCsv(truth, demoGroundTruth(), options);
    out << "wrote " << asf.string() << ", " << amc.string() << " (" << clip.motion.frameCount() << " frames at "
        << clip.motion.fps << " fps) and " << truth.string() << '\n';
    return ExitOk;
}

CommandAction addMakeDemoCommand(CLI::App& app)
{
    auto options = std::make_shared<MakeDemoOptions>();
    CLI::App* command = app.add_subcommand("make-demo", "Write the generated demo clip and its ground truth (as in data/)");
    command->add_option("-o,--out", options->outFolder, "Output folder (created if missing)")->required();
    command->add_flag("--force", options->force, "Overwrite existing files");
    return [options](std::ostream& out, std::ostream&) { return runMakeDemo(*options, out); };
}

} // namespace motioncuts::cli
