// SPDX-License-Identifier: MIT
#include "core/io/cuts_writer.h"

#include "core/io/atomic_file_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace motioncuts {

namespace {

std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quotedText = "\"";
    for (char c : text) {
        if (c == '"')
            quotedText += '"';
        quotedText += c;
    }
    return quotedText + '"';
}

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

} // namespace

std::string jsonQuoted(const std::string& text)
{
    std::string out = "\"";
    for (unsigned char c : text) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (c < 0x20) {
                static const char* hex = "0123456789abcdef";
                out += "\\u00";
                out += hex[c >> 4];
                out += hex[c & 15];
            } else {
                out += char(c);
            }
        }
    }
    return out + '"';
}

void writeCutsCsv(const std::filesystem::path& path, const std::vector<CutSegment>& segments,
                  const WriteOptions& options)
{
    checkSegments(segments);
    std::string text = "start_frame,end_frame,label\n";
    for (const CutSegment& s : segments)
        text += std::to_string(s.firstFrame) + ',' + std::to_string(s.lastFrame) + ',' + csvField(s.label) + '\n';
    AtomicFileWriter::writeFile(path, text, options.overwrite);
}

void writeCutsJson(const std::filesystem::path& path, const std::vector<CutSegment>& segments,
                   const JsonMetadata& metadata, const WriteOptions& options)
{
    checkSegments(segments);
    std::string text = "{\n";
    for (const auto& [key, value] : metadata) {
        if (value.empty())
            throw std::invalid_argument("writeCutsJson: empty JSON value for key '" + key + "'");
        text += "  " + jsonQuoted(key) + ": " + value + ",\n";
    }
    text += "  \"segments\": [";
    for (size_t i = 0; i < segments.size(); ++i) {
        const CutSegment& s = segments[i];
        text += i == 0 ? "\n" : ",\n";
        text += "    {\"start_frame\": " + std::to_string(s.firstFrame) + ", \"end_frame\": "
                + std::to_string(s.lastFrame) + ", \"label\": " + jsonQuoted(s.label) + "}";
    }
    text += segments.empty() ? "]\n}\n" : "\n  ]\n}\n";
    AtomicFileWriter::writeFile(path, text, options.overwrite);
}

void writeAudacityLabels(const std::filesystem::path& path, const std::vector<CutSegment>& segments, double fps,
                         const WriteOptions& options, int originFrame)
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
    AtomicFileWriter::writeFile(path, text, options.overwrite);
}

} // namespace motioncuts
