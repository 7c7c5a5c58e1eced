// SPDX-License-Identifier: MIT
#include "core/io/cuts_writer.h"

#include "core/io/atomic_file_writer.h"
#include "core/io/csv_writer.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace motioncuts {

namespace {

std::string shortest(double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

void checkSegments(const std::vector<CutSegment>& segments)
{
    for (const CutSegment& s : segments)
        if (s.lastFrame < s.firstFrame)
            throw std::invalid_argument("cut segment with lastFrame " + std::to_string(s.lastFrame)
                                        + " before firstFrame " + std::to_string(s.firstFrame));
}

// Compact JSON text; bytes that are not UTF-8 become U+FFFD, so the output is always valid.
template <typename Json>
std::string dumpJson(const Json& value)
{
    return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

} // namespace

std::string jsonQuoted(const std::string& text)
{
    return dumpJson(nlohmann::json(text));
}

std::string formatCutsCsv(const std::vector<CutSegment>& segments)
{
    checkSegments(segments);
    CsvWriter csv;
    csv.add("start_frame").add("end_frame").add("label").endRow();
    for (const CutSegment& s : segments) {
        csv.add(s.firstFrame).add(s.lastFrame).add(s.label);
        csv.endRow();
    }
    return csv.text();
}

void writeCutsCsv(const std::filesystem::path& path, const std::vector<CutSegment>& segments,
                  const WriteOptions& options)
{
    AtomicFileWriter::writeFile(path, formatCutsCsv(segments), options.overwrite);
}

std::string formatCutsJson(const std::vector<CutSegment>& segments, const JsonMetadata& metadata)
{
    checkSegments(segments);
    // The layout (one metadata entry per line, one segment per line) is kept by hand so the
    // files stay easy to read and diff; every key and value is written by nlohmann-json.
    std::string text = "{\n";
    for (const auto& [key, value] : metadata) {
        if (value.empty())
            throw std::invalid_argument("writeCutsJson: empty JSON value for key '" + key + "'");
        nlohmann::ordered_json parsed;
        try {
            parsed = nlohmann::ordered_json::parse(value);
        } catch (const nlohmann::json::exception& e) {
            throw std::invalid_argument("writeCutsJson: the value for key '" + key + "' is not JSON: " + e.what());
        }
        text += "  " + jsonQuoted(key) + ": " + dumpJson(parsed) + ",\n";
    }
    text += "  \"segments\": [";
    for (size_t i = 0; i < segments.size(); ++i) {
        const CutSegment& s = segments[i];
        text += i == 0 ? "\n" : ",\n";
        text += "    {\"start_frame\": " + std::to_string(s.firstFrame) + ", \"end_frame\": "
                + std::to_string(s.lastFrame) + ", \"label\": " + jsonQuoted(s.label) + "}";
    }
    text += segments.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return text;
}

void writeCutsJson(const std::filesystem::path& path, const std::vector<CutSegment>& segments,
                   const JsonMetadata& metadata, const WriteOptions& options)
{
    AtomicFileWriter::writeFile(path, formatCutsJson(segments, metadata), options.overwrite);
}

std::string formatAudacityLabels(const std::vector<CutSegment>& segments, double fps, int originFrame)
{
    if (!(fps > 0) || !std::isfinite(fps))
        throw std::invalid_argument("writeAudacityLabels: fps must be positive");
    checkSegments(segments);
    std::string text;
    for (const CutSegment& s : segments) {
        std::string label = s.label;
        for (char& c : label)
            if (c == '\t' || c == '\n' || c == '\r')
                c = ' ';
        text += shortest((s.firstFrame - originFrame) / fps) + '\t' + shortest((s.lastFrame - originFrame + 1) / fps)
                + '\t' + label + '\n';
    }
    return text;
}

void writeAudacityLabels(const std::filesystem::path& path, const std::vector<CutSegment>& segments, double fps,
                         const WriteOptions& options, int originFrame)
{
    AtomicFileWriter::writeFile(path, formatAudacityLabels(segments, fps, originFrame), options.overwrite);
}

} // namespace motioncuts
