// SPDX-License-Identifier: MIT
// Read speed of the Acclaim readers on the real CMU subject-86 clips, in MB/s of AMC text.
// Parse: text already in memory (the parser alone). ReadFile: file to Motion (I/O included,
// warm page cache).

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/text_file.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

using namespace motioncuts;

namespace {

std::string sharedPath(const std::string& relative)
{
    return (std::filesystem::path(MOTIONCUTS_SHARED_DATA_DIR) / relative).string();
}

bool haveData(benchmark::State& state, const std::string& path)
{
    if (std::filesystem::exists(path))
        return true;
    state.SkipWithError(("shared CMU data not found at " + path
                         + "; configure with -DMOTIONCUTS_SHARED_DATA=/path/to/shared/data")
                            .c_str());
    return false;
}

void parseAmc(benchmark::State& state, const std::string& name)
{
    const std::string asf = sharedPath("cmu/86/86.asf");
    const std::string amc = sharedPath("cmu/86/" + name);
    if (!haveData(state, amc))
        return;
    const Skeleton skeleton = AsfReader::readFile(asf);
    const std::string text = TextFile::read(amc);
    for (auto _ : state) {
        Motion motion = AmcReader::parse(text, skeleton, amc);
        benchmark::DoNotOptimize(motion.values.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
}

void readAmcFile(benchmark::State& state, const std::string& name)
{
    const std::string asf = sharedPath("cmu/86/86.asf");
    const std::string amc = sharedPath("cmu/86/" + name);
    if (!haveData(state, amc))
        return;
    const Skeleton skeleton = AsfReader::readFile(asf);
    const auto bytes = int64_t(std::filesystem::file_size(amc));
    for (auto _ : state) {
        Motion motion = AmcReader::readFile(amc, skeleton);
        benchmark::DoNotOptimize(motion.values.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * bytes);
}

void readAsfFile(benchmark::State& state)
{
    const std::string asf = sharedPath("cmu/86/86.asf");
    if (!haveData(state, asf))
        return;
    const auto bytes = int64_t(std::filesystem::file_size(asf));
    for (auto _ : state) {
        Skeleton skeleton = AsfReader::readFile(asf);
        benchmark::DoNotOptimize(skeleton.bones.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * bytes);
}

} // namespace

BENCHMARK_CAPTURE(parseAmc, 86_01, std::string("86_01.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parseAmc, 86_09, std::string("86_09.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readAmcFile, 86_01, std::string("86_01.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readAmcFile, 86_09, std::string("86_09.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK(readAsfFile)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
