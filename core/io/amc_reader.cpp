// SPDX-License-Identifier: MIT
#include "core/io/amc_reader.h"

#include "core/io/parse_error.h"
#include "core/io/text_file.h"
#include "core/io/text_scanner.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace motioncuts {

namespace {

constexpr double kMaxMagnitude = 1e6; // larger AMC values are corrupt, not motion

// Bone name -> index, case-folded once up front; lookups fold into a reused buffer.
class BoneLookup {
public:
    explicit BoneLookup(const Skeleton& skeleton)
    {
        for (size_t i = 0; i < skeleton.joints.size(); ++i) {
            fold(skeleton.joints[i].name);
            m_map.emplace(m_buffer, int(i));
        }
    }
    int find(std::string_view name)
    {
        fold(name);
        const auto it = m_map.find(m_buffer);
        return it == m_map.end() ? -1 : it->second;
    }

private:
    void fold(std::string_view name)
    {
        m_buffer.assign(name.data(), name.size()); // reuses capacity: no allocation per line
        for (char& c : m_buffer)
            if (c >= 'A' && c <= 'Z')
                c = char(c - 'A' + 'a');
    }
    std::unordered_map<std::string, int> m_map;
    std::string m_buffer;
};

bool looksLikeFrameNumber(std::string_view token)
{
    const char c = token.front();
    return (c >= '0' && c <= '9') || ((c == '-' || c == '+') && token.size() > 1 && token[1] >= '0' && token[1] <= '9');
}

std::string dofList(const Joint& bone)
{
    std::string text;
    for (Channel c : bone.channels) {
        if (!text.empty())
            text += ' ';
        text += channelName(c);
    }
    return text;
}

} // namespace

Motion AmcReader::readFile(const std::string& path, const Skeleton& skeleton, const AmcReadOptions& options)
{
    const TextFile text = TextFile::read(path);
    return parse(text, skeleton, path, options);
}

Motion AmcReader::parse(std::string_view text, const Skeleton& skeleton, const std::string& path,
                        const AmcReadOptions& options)
{
    if (!(options.fps > 0.0) || !std::isfinite(options.fps))
        throw std::invalid_argument("AmcReadOptions::fps must be a positive number");
    if (skeleton.joints.empty())
        throw std::invalid_argument("AmcReader: the skeleton has no bones");
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw ParseError(path, 0, 0, "empty file; expected AMC motion data");

    TextScanner scanner(text, path);
    Motion motion;
    motion.fps = options.fps;
    motion.channelCount = skeleton.channelCount();
    const std::vector<int> offsets = skeleton.channelOffsets();
    const size_t boneCount = skeleton.joints.size();
    const size_t channels = size_t(motion.channelCount);
    size_t requiredBones = 0; // bones with dofs: must appear in every frame
    for (const Joint& bone : skeleton.joints)
        requiredBones += bone.channels.empty() ? 0 : 1;

    BoneLookup lookup(skeleton);
    std::vector<int> seenInFrame(boneCount, -1); // frame row in which the bone was last seen
    std::vector<int> seenLine(boneCount, 0);
    std::vector<int> predicted;                   // bone order of the previous frame
    predicted.reserve(boneCount);
    std::vector<int> current;
    current.reserve(boneCount);

    long long frameNumber = 0;
    int frameLine = 0;
    int row = -1;
    size_t bonesInFrame = 0;
    size_t firstFrameOffset = 0;
    bool haveFrame = false;

    auto checkFrameComplete = [&](int atLine) {
        if (!haveFrame || bonesInFrame == requiredBones)
            return;
        for (size_t b = 0; b < boneCount; ++b)
            if (!skeleton.joints[b].channels.empty() && seenInFrame[b] != row)
                throw ParseError(path, atLine, 0,
                                 "frame " + std::to_string(frameNumber) + " (line " + std::to_string(frameLine)
                                     + ") has " + std::to_string(bonesInFrame) + " of " + std::to_string(requiredBones)
                                     + " bones; bone " + TextScanner::quote(skeleton.joints[b].name) + " is missing"
                                     + (atLine == scanner.lineNumber() && scanner.atEnd() ? " (file truncated?)" : ""));
    };

    while (scanner.nextLine()) {
        const std::string_view token = scanner.nextToken();
        if (token.empty()) {
            // Blank line, or a comment: keep the leading comment lines for export.
            const std::string_view line = scanner.line();
            const size_t hash = line.find_first_not_of(" \t");
            if (!haveFrame && hash != std::string_view::npos && line[hash] == '#')
                motion.headerLines.emplace_back(line);
            continue;
        }
        if (token.front() == ':') {
            if (haveFrame)
                scanner.fail("keyword " + TextScanner::quote(token) + " after the first frame; expected bone data",
                             token);
            const std::string_view keyword = token.substr(1);
            if (equalsIgnoringCase(keyword, "FULLY-SPECIFIED"))
                ;
            else if (equalsIgnoringCase(keyword, "DEGREES"))
                motion.anglesInDegrees = true;
            else if (equalsIgnoringCase(keyword, "RADIANS"))
                motion.anglesInDegrees = false;
            else
                scanner.fail("unknown keyword " + TextScanner::quote(token)
                                 + "; expected :FULLY-SPECIFIED, :DEGREES or :RADIANS",
                             token);
            if (!scanner.lineDone()) {
                const std::string_view extra = scanner.nextToken();
                scanner.fail("unexpected " + TextScanner::quote(extra) + " after " + std::string(token), extra);
            }
            continue;
        }
        if (looksLikeFrameNumber(token) && scanner.lineDone()) {
            const int number = scanner.toInt(token, "frame number");
            checkFrameComplete(scanner.lineNumber());
            if (haveFrame && number != frameNumber + 1)
                scanner.fail("frame number " + std::to_string(number) + " follows frame " + std::to_string(frameNumber)
                                 + "; expected " + std::to_string(frameNumber + 1)
                                 + " (frame numbers must increase by exactly 1)",
                             token);
            if (!haveFrame) {
                motion.firstFrame = number;
                firstFrameOffset = size_t(token.data() - text.data());
            } else if (row == 0 && channels > 0) {
                // One allocation for the whole file, estimated from the first frame's size.
                const size_t frameBytes = size_t(token.data() - text.data()) - firstFrameOffset;
                const size_t estimate = text.size() / std::max<size_t>(frameBytes, 1) + 2;
                motion.values.reserve(estimate * channels);
            }
            haveFrame = true;
            frameNumber = number;
            frameLine = scanner.lineNumber();
            ++row;
            bonesInFrame = 0;
            predicted.swap(current);
            current.clear();
            motion.values.resize(motion.values.size() + channels);
            continue;
        }

        // A bone line. Bones usually come in the previous frame's order: try that first.
        int bone = -1;
        const size_t position = current.size();
        if (position < predicted.size()) {
            const int guess = predicted[position];
            const std::string& name = skeleton.joints[size_t(guess)].name;
            if (token == name || equalsIgnoringCase(token, name)) // exact first: the usual case, inline
                bone = guess;
        }
        if (bone < 0)
            bone = lookup.find(token);
        if (bone < 0) {
            if (looksLikeFrameNumber(token))
                scanner.fail("expected a frame number alone on its line, or a bone name, found "
                                 + TextScanner::quote(token) + " followed by more values",
                             token);
            scanner.fail("unknown bone " + TextScanner::quote(token) + "; the skeleton has no bone of that name", token);
        }
        if (!haveFrame)
            scanner.fail("bone data before the first frame number; expected a frame number line", token);
        const Joint& info = skeleton.joints[size_t(bone)];
        if (seenInFrame[size_t(bone)] == row)
            scanner.fail("bone " + TextScanner::quote(info.name) + " appears twice in frame " + std::to_string(frameNumber)
                             + " (first at line " + std::to_string(seenLine[size_t(bone)]) + ")",
                         token);
        seenInFrame[size_t(bone)] = row;
        seenLine[size_t(bone)] = scanner.lineNumber();
        current.push_back(bone);
        if (!info.channels.empty())
            ++bonesInFrame;

        double* out = motion.values.data() + size_t(row) * channels + size_t(offsets[size_t(bone)]);
        const size_t dofCount = info.channels.size();
        // Hot loop: numbers are parsed in place, straight from the line, no tokenising first.
        const char* p = token.data() + token.size();
        const char* const lineEnd = scanner.line().data() + scanner.line().size();
        for (size_t k = 0; k < dofCount; ++k) {
            while (p < lineEnd && TextScanner::isSpace(*p))
                ++p;
            if (p == lineEnd || *p == '#')
                scanner.fail("bone " + TextScanner::quote(info.name) + " has " + std::to_string(k) + " values; expected "
                                 + std::to_string(dofCount) + " (" + dofList(info) + ")"
                                 + (scanner.atEnd() ? " (file truncated?)" : ""),
                             std::string_view(lineEnd, 0));
            double number = 0.0;
            const char* stop = p;
            if (!TextScanner::parseShortDecimal(p, lineEnd, number, stop) || (stop < lineEnd && !TextScanner::isSpace(*stop))
                || !(std::abs(number) <= kMaxMagnitude)) {
                // Anything unusual: the checked path parses it or explains what is wrong.
                stop = p;
                while (stop < lineEnd && !TextScanner::isSpace(*stop))
                    ++stop;
                number = scanner.toDouble(std::string_view(p, size_t(stop - p)),
                                          "value of " + info.name + " " + std::string(channelName(info.channels[k])),
                                          kMaxMagnitude);
            }
            out[k] = number;
            p = stop;
        }
        while (p < lineEnd && TextScanner::isSpace(*p))
            ++p;
        if (p < lineEnd && *p != '#') {
            const char* stop = p;
            while (stop < lineEnd && !TextScanner::isSpace(*stop))
                ++stop;
            scanner.fail("bone " + TextScanner::quote(info.name) + " has more than " + std::to_string(dofCount)
                             + " values; expected " + std::to_string(dofCount)
                             + (dofCount ? " (" + dofList(info) + ")" : std::string(" (it has no dofs)")),
                         std::string_view(p, size_t(stop - p)));
        }
    }
    if (!haveFrame)
        throw ParseError(path, scanner.lineNumber(), 0, "no frames; expected a frame number line followed by bone data");
    checkFrameComplete(scanner.lineNumber());
    if (motion.values.capacity() > motion.values.size() + motion.values.size() / 2)
        motion.values.shrink_to_fit();
    return motion;
}

} // namespace motioncuts
