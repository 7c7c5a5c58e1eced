// SPDX-License-Identifier: MIT
#include "core/io/bvh_reader.h"

#include "core/io/parse_error.h"
#include "core/io/text_file.h"
#include "core/io/text_scanner.h"
#include "core/skeleton/clip_conventions.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace motioncuts {

namespace {

std::optional<Channel> bvhChannel(std::string_view name)
{
    static constexpr std::pair<std::string_view, Channel> kNames[] = {
        {"Xposition", Channel::TX},
        {"Yposition", Channel::TY},
        {"Zposition", Channel::TZ},
        {"Xrotation", Channel::RX},
        {"Yrotation", Channel::RY},
        {"Zrotation", Channel::RZ},
    };
    for (const auto& [text, channel] : kNames)
        if (equalsIgnoringCase(name, text))
            return channel;
    return std::nullopt;
}

constexpr double kMaxMagnitude = 1e6; // beyond this a value is garbage, not a pose

class BvhParser {
public:
    BvhParser(std::string_view text, const std::string& path)
        : m_text(text)
        , m_scanner(text, path) // braces are tokens of their own: no extra separators
        , m_path(path)
    {
    }

    Clip run(const BvhReadOptions& options);

private:
    void parseHierarchy();
    void parseJointBody(int joint, int openLine, bool braceOnLine);
    void parseMotion(Motion& motion);
    std::string_view expectToken(std::string_view what);
    void expectLineEnd(std::string_view after);
    std::string_view jointName(std::string_view keyword, std::string_view keywordToken, bool& braceOnLine);
    void expectOpenBrace(std::string_view after);
    std::string_view headerValue(std::string_view keyword, std::string_view what);
    glm::dvec3 parseOffset();
    [[noreturn]] void failAt(int line, int column, const std::string& message) const
    {
        throw ParseError(m_path, line, column, message);
    }

    std::string_view m_text;
    TextScanner m_scanner;
    std::string m_path;
    Skeleton m_skeleton;
    std::unordered_map<std::string, int> m_lineOfName; // folded name -> line
};

std::string_view BvhParser::expectToken(std::string_view what)
{
    while (m_scanner.lineDone())
        if (!m_scanner.nextContentLine())
            failAt(m_scanner.lineNumber(), 0, "the file ends where " + std::string(what) + " was expected");
    return m_scanner.nextToken();
}

void BvhParser::expectLineEnd(std::string_view after)
{
    if (!m_scanner.lineDone()) {
        const std::string_view extra = m_scanner.nextToken();
        m_scanner.fail("unexpected " + TextScanner::quote(extra) + " after " + std::string(after), extra);
    }
}

// The name after ROOT or JOINT is the rest of the line (names hold spaces: "Left Up Leg"), less
// a '{' some exporters write on the same line.
std::string_view BvhParser::jointName(std::string_view keyword, std::string_view keywordToken, bool& braceOnLine)
{
    std::string_view name = m_scanner.restOfLine();
    braceOnLine = !name.empty() && name.back() == '{';
    if (braceOnLine) {
        name.remove_suffix(1);
        while (!name.empty() && TextScanner::isSpace(name.back()))
            name.remove_suffix(1);
    }
    if (name.empty())
        m_scanner.fail(std::string(keyword) + " needs a name, e.g. '" + std::string(keyword) + " Hips'", keywordToken);
    return name;
}

void BvhParser::expectOpenBrace(std::string_view after)
{
    const std::string_view brace = expectToken("'{' after " + std::string(after));
    if (brace != "{")
        m_scanner.fail("expected '{' after " + std::string(after) + ", found " + TextScanner::quote(brace), brace);
}

glm::dvec3 BvhParser::parseOffset()
{
    glm::dvec3 v;
    for (int k = 0; k < 3; ++k) {
        const std::string_view token = m_scanner.nextToken();
        if (token.empty())
            m_scanner.fail("OFFSET needs three numbers (x y z), found " + std::to_string(k),
                m_scanner.line().substr(m_scanner.line().size()));
        v[k] = m_scanner.toDouble(token, "OFFSET value", kMaxMagnitude);
    }
    expectLineEnd("OFFSET x y z");
    return v;
}

Clip BvhParser::run(const BvhReadOptions& options)
{
    if (!m_scanner.nextContentLine())
        failAt(0, 0, "empty file; expected a BVH file starting with HIERARCHY");
    const std::string_view first = m_scanner.nextToken();
    if (!equalsIgnoringCase(first, "HIERARCHY"))
        m_scanner.fail("expected HIERARCHY at the start of a BVH file, found " + TextScanner::quote(first), first);
    expectLineEnd("HIERARCHY");
    parseHierarchy();

    Clip clip;
    clip.format = ClipFormat::Bvh;
    clip.motion.firstFrame = 1;
    clip.motion.anglesInDegrees = true;
    clip.motion.channelCount = m_skeleton.channelCount();
    parseMotion(clip.motion);

    m_skeleton.rootJoint = topMovingJoint(m_skeleton, clip.motion);
    if (options.up && options.metresPerUnit) {
        m_skeleton.up = *options.up;
        m_skeleton.metresPerUnit = *options.metresPerUnit;
    } else {
        const UpAndUnit guess = guessUpAndUnit(m_skeleton, clip.motion, options.up);
        m_skeleton.up = guess.up;
        m_skeleton.metresPerUnit = options.metresPerUnit ? *options.metresPerUnit : guess.metresPerUnit;
    }
    clip.skeleton = std::move(m_skeleton);
    return clip;
}

void BvhParser::parseHierarchy()
{
    const std::string_view root = expectToken("ROOT");
    if (equalsIgnoringCase(root, "MOTION"))
        m_scanner.fail("empty hierarchy: MOTION before any ROOT; expected 'ROOT name'", root);
    if (!equalsIgnoringCase(root, "ROOT"))
        m_scanner.fail("expected ROOT after HIERARCHY, found " + TextScanner::quote(root), root);
    bool braceOnLine = false;
    const std::string_view name = jointName("ROOT", root, braceOnLine);
    Joint joint;
    joint.name = std::string(name);
    joint.translationReplacesOffset = true;
    joint.firstListedRotationFirst = false;
    m_lineOfName.emplace(foldedCase(name), m_scanner.lineNumber());
    m_skeleton.joints.push_back(std::move(joint));
    parseJointBody(0, m_scanner.lineNumber(), braceOnLine);
}

// Iterative over an explicit stack of open joints: a 100,000-deep file cannot overflow it.
void BvhParser::parseJointBody(int top, int topLine, bool braceOnLine)
{
    struct Open {
        int joint; // -1: an End Site
        int line;
        bool haveOffset;
        bool haveChannels;
    };
    std::vector<Open> open;
    if (!braceOnLine)
        expectOpenBrace("ROOT " + TextScanner::quote(m_skeleton.joints[size_t(top)].name));
    open.push_back({top, topLine, false, false});
    while (!open.empty()) {
        Open& current = open.back();
        const std::string label = current.joint < 0
            ? std::string("End Site")
            : "joint " + TextScanner::quote(m_skeleton.joints[size_t(current.joint)].name);
        const std::string_view token
            = expectToken("'}' closing " + label + " (opened at line " + std::to_string(current.line) + ")");
        if (token == "}") {
            if (!current.haveOffset)
                failAt(current.line, 0, label + " has no OFFSET");
            open.pop_back();
            continue;
        }
        if (equalsIgnoringCase(token, "OFFSET")) {
            if (current.haveOffset)
                m_scanner.fail("second OFFSET in " + label, token);
            const glm::dvec3 offset = parseOffset();
            current.haveOffset = true;
            if (current.joint >= 0)
                m_skeleton.joints[size_t(current.joint)].offset = offset;
            else
                m_skeleton.joints[size_t(open[open.size() - 2].joint)].endSite = offset;
            continue;
        }
        if (equalsIgnoringCase(token, "CHANNELS")) {
            if (current.joint < 0)
                m_scanner.fail("an End Site has no CHANNELS", token);
            if (current.haveChannels)
                m_scanner.fail("second CHANNELS in " + label, token);
            const std::string_view countToken = m_scanner.nextToken();
            if (countToken.empty())
                m_scanner.fail(
                    "CHANNELS needs a count and the channel names, e.g. 'CHANNELS 3 Zrotation Xrotation Yrotation'",
                    token);
            const int count = m_scanner.toInt(countToken, "channel count");
            if (count < 0 || count > 6)
                m_scanner.fail("channel count " + std::to_string(count) + "; expected 0 to 6", countToken);
            Joint& joint = m_skeleton.joints[size_t(current.joint)];
            for (int c = 0; c < count; ++c) {
                const std::string_view channelName = m_scanner.nextToken();
                if (channelName.empty())
                    m_scanner.fail("CHANNELS " + std::to_string(count) + " lists " + std::to_string(c)
                            + " channel names; expected " + std::to_string(count),
                        m_scanner.line().substr(m_scanner.line().size()));
                const auto channel = bvhChannel(channelName);
                if (!channel)
                    m_scanner.fail("unknown channel " + TextScanner::quote(channelName)
                            + "; expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation",
                        channelName);
                for (Channel existing : joint.channels)
                    if (existing == *channel)
                        m_scanner.fail("channel " + TextScanner::quote(channelName) + " listed twice", channelName);
                joint.channels.push_back(*channel);
            }
            if (!m_scanner.lineDone()) {
                const std::string_view extra = m_scanner.nextToken();
                m_scanner.fail("CHANNELS " + std::to_string(count) + " is followed by more names than its count ("
                        + TextScanner::quote(extra) + ")",
                    extra);
            }
            current.haveChannels = true;
            continue;
        }
        if (equalsIgnoringCase(token, "JOINT")) {
            if (current.joint < 0)
                m_scanner.fail("a JOINT inside an End Site; expected '}'", token);
            bool jointBraceOnLine = false;
            const std::string_view name = jointName("JOINT", token, jointBraceOnLine);
            const auto [it, inserted] = m_lineOfName.emplace(foldedCase(name), m_scanner.lineNumber());
            if (!inserted)
                m_scanner.fail("joint name " + TextScanner::quote(name) + " used twice (first at line "
                        + std::to_string(it->second) + ")",
                    name);
            Joint joint;
            joint.name = std::string(name);
            joint.parent = current.joint;
            joint.translationReplacesOffset = true;
            joint.firstListedRotationFirst = false;
            m_skeleton.joints.push_back(std::move(joint));
            const int line = m_scanner.lineNumber();
            if (!jointBraceOnLine)
                expectOpenBrace("JOINT " + TextScanner::quote(name));
            open.push_back({int(m_skeleton.joints.size()) - 1, line, false, false});
            continue;
        }
        if (equalsIgnoringCase(token, "End")) {
            const std::string_view site = m_scanner.nextToken();
            if (!equalsIgnoringCase(site, "Site"))
                m_scanner.fail(
                    "expected 'End Site', found 'End " + std::string(site) + "'", site.empty() ? token : site);
            if (current.joint < 0)
                m_scanner.fail("an End Site inside an End Site", token);
            if (m_skeleton.joints[size_t(current.joint)].endSite)
                m_scanner.fail("second End Site in " + label, token);
            const int line = m_scanner.lineNumber();
            const std::string_view next = m_scanner.nextToken();
            if (next.empty())
                expectOpenBrace("End Site");
            else if (next != "{")
                m_scanner.fail("unexpected " + TextScanner::quote(next) + " after End Site; expected '{'", next);
            open.push_back({-1, line, false, false});
            continue;
        }
        if (equalsIgnoringCase(token, "MOTION") || equalsIgnoringCase(token, "ROOT"))
            m_scanner.fail(TextScanner::quote(token) + " before the '}' closing " + label + " (opened at line "
                    + std::to_string(current.line) + "); the braces are unbalanced",
                token);
        m_scanner.fail("unexpected " + TextScanner::quote(token) + " in " + label
                + "; expected OFFSET, CHANNELS, JOINT, End Site or '}'",
            token);
    }
}

// The value after "Frames:" or "Frame Time:": the keyword's last word may carry the colon
// ("Frames:"), stand apart from it ("Frames :") or be glued to the value ("Frames:273").
std::string_view BvhParser::headerValue(std::string_view keyword, std::string_view what)
{
    const std::string_view token = m_scanner.nextToken();
    const std::string colon = std::string(keyword) + ":";
    std::string_view value;
    if (equalsIgnoringCase(token, keyword)) {
        value = m_scanner.nextToken();
        if (value == ":")
            value = m_scanner.nextToken();
    } else if (token.size() >= colon.size() && equalsIgnoringCase(token.substr(0, colon.size()), colon)) {
        value = token.size() > colon.size() ? token.substr(colon.size()) : m_scanner.nextToken();
    } else {
        m_scanner.fail("expected '" + std::string(what) + "', found " + TextScanner::quote(token),
            token.empty() ? m_scanner.line().substr(m_scanner.line().size()) : token);
    }
    if (value.empty())
        m_scanner.fail("'" + std::string(what) + "' needs its value", m_scanner.line().substr(m_scanner.line().size()));
    return value;
}

void BvhParser::parseMotion(Motion& motion)
{
    // MOTION, "Frames: N", "Frame Time: T". A token left on the line of the last '}' is
    // looked at too: "} }" must not pass for balanced braces.
    if (m_scanner.lineDone() && !m_scanner.nextContentLine())
        failAt(m_scanner.lineNumber(), 0, "the file ends after the hierarchy; expected MOTION");
    std::string_view token = m_scanner.nextToken();
    if (token == "}")
        m_scanner.fail("a '}' without a joint to close; the braces are unbalanced", token);
    if (equalsIgnoringCase(token, "ROOT"))
        m_scanner.fail("a second ROOT; MotionCuts reads one skeleton per file", token);
    if (!equalsIgnoringCase(token, "MOTION"))
        m_scanner.fail("expected MOTION after the hierarchy, found " + TextScanner::quote(token), token);
    expectLineEnd("MOTION");

    if (!m_scanner.nextContentLine())
        failAt(m_scanner.lineNumber(), 0, "the file ends after MOTION; expected 'Frames: N'");
    token = headerValue("Frames", "Frames: N");
    const int frameCountLine = m_scanner.lineNumber();
    long long frames = 0;
    {
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), frames);
        if (ec != std::errc() || end != token.data() + token.size() || frames < 0)
            m_scanner.fail("frame count " + TextScanner::quote(token) + " is not a whole number >= 0", token);
        if (frames > std::numeric_limits<int>::max())
            m_scanner.fail("frame count " + TextScanner::quote(token) + " is beyond the "
                    + std::to_string(std::numeric_limits<int>::max()) + " frames a clip may hold",
                token);
    }
    expectLineEnd("Frames: N");

    if (!m_scanner.nextContentLine())
        failAt(m_scanner.lineNumber(), 0, "the file ends after 'Frames:'; expected 'Frame Time: T'");
    token = m_scanner.nextToken();
    if (!equalsIgnoringCase(token, "Frame"))
        m_scanner.fail("expected 'Frame Time: T' after 'Frames:', found " + TextScanner::quote(token), token);
    token = headerValue("Time", "Frame Time: T");
    const double frameTime = m_scanner.toDouble(token, "frame time", 1e6);
    if (!(frameTime > 0.0))
        m_scanner.fail("frame time " + TextScanner::quote(token) + " must be > 0 seconds", token);
    expectLineEnd("Frame Time: T");
    // Exporters print the frame time to ~7 digits (0.0333333, 0.0083333): a rate within 1e-4 of
    // a whole number of frames per second is that number, so that 120 fps resamples to 30 by an
    // exact factor. Other rates (29.97 fps) are kept as written.
    const double rate = 1.0 / frameTime;
    const double wholeRate = std::round(rate);
    motion.fps = wholeRate >= 1.0 && std::abs(rate - wholeRate) <= 1e-4 * wholeRate ? wholeRate : rate;

    const size_t channels = size_t(motion.channelCount);
    // Each value takes at least two bytes ("0 "): refuse an absurd Frames: before allocating.
    const size_t remaining = m_text.size();
    if (channels > 0 && size_t(frames) > remaining / (2 * channels) + 1)
        failAt(frameCountLine, 0,
            "'Frames: " + std::to_string(frames) + "' cannot fit in the " + std::to_string(remaining) + "-byte file ("
                + std::to_string(channels) + " values a frame)");
    if (channels == 0 && frames > 0)
        failAt(frameCountLine, 0, "the hierarchy defines no channels, so its frames hold no motion");
    // Filled in place, row by row (every row is checked complete before the next).
    motion.values.resize(size_t(frames) * channels);

    long long row = 0;
    while (m_scanner.nextLine()) {
        const std::string_view line = m_scanner.line();
        const char* p = line.data();
        const char* end = p + line.size();
        while (p < end && TextScanner::isSpace(*p))
            ++p;
        if (p == end)
            continue; // blank lines (a trailing one is common)
        if (row == frames)
            m_scanner.fail("more motion lines than 'Frames: " + std::to_string(frames) + "' (line "
                    + std::to_string(frameCountLine) + ")",
                std::string_view(p, 0));
        double* const out = motion.values.data() + size_t(row) * channels;
        size_t count = 0;
        while (p < end) {
            double value = 0.0;
            const char* stop = p;
            if (!TextScanner::parseShortDecimal(p, end, value, stop)) {
                const char* first = *p == '+' ? p + 1 : p;
                const auto result = std::from_chars(first, end, value);
                stop = result.ptr;
                if (result.ec != std::errc() || (stop < end && !TextScanner::isSpace(*stop))) {
                    const char* tokenEnd = p;
                    while (tokenEnd < end && !TextScanner::isSpace(*tokenEnd))
                        ++tokenEnd;
                    const std::string_view bad(p, size_t(tokenEnd - p));
                    if (result.ec != std::errc::result_out_of_range || tokenEnd != stop)
                        m_scanner.fail("expected a number, found " + TextScanner::quote(bad), bad);
                    // Out of a double's range: too small ("1e-400") is zero, too large is garbage.
                    const size_t e = bad.find_first_of("eE");
                    if (e == std::string_view::npos || e + 1 >= bad.size() || bad[e + 1] != '-')
                        m_scanner.fail("value " + TextScanner::quote(bad) + " is beyond 1e6 in magnitude", bad);
                    value = 0.0;
                }
            } else if (stop < end && !TextScanner::isSpace(*stop)) {
                const char* tokenEnd = stop;
                while (tokenEnd < end && !TextScanner::isSpace(*tokenEnd))
                    ++tokenEnd;
                m_scanner.fail(
                    "expected a number, found " + TextScanner::quote(std::string_view(p, size_t(tokenEnd - p))),
                    std::string_view(p, size_t(tokenEnd - p)));
            }
            if (!(std::abs(value) <= kMaxMagnitude))
                m_scanner.fail("value " + TextScanner::quote(std::string_view(p, size_t(stop - p)))
                        + (std::isfinite(value) ? " is beyond 1e6 in magnitude" : " is not a finite number"),
                    std::string_view(p, size_t(stop - p)));
            if (count == channels)
                m_scanner.fail("motion line " + std::to_string(row + 1) + " has more than the "
                        + std::to_string(channels) + " values the hierarchy's CHANNELS define",
                    std::string_view(p, size_t(stop - p)));
            out[count++] = value;
            p = stop;
            while (p < end && TextScanner::isSpace(*p))
                ++p;
        }
        if (count < channels)
            m_scanner.fail("motion line " + std::to_string(row + 1) + " has " + std::to_string(count)
                    + " values; the hierarchy's CHANNELS define " + std::to_string(channels),
                line.substr(line.size()));
        ++row;
    }
    if (row < frames)
        failAt(m_scanner.lineNumber(), 0,
            "the file ends after " + std::to_string(row) + " motion lines; 'Frames: " + std::to_string(frames)
                + "' (line " + std::to_string(frameCountLine) + ") promised more");
}

} // namespace

Clip BvhReader::readFile(const std::string& path, const BvhReadOptions& options)
{
    const TextFile text = TextFile::read(path);
    Clip clip = parse(text, path, options);
    clip.motionPath = path;
    return clip;
}

Clip BvhReader::parse(std::string_view text, const std::string& pathForErrors, const BvhReadOptions& options)
{
    if (options.metresPerUnit && !(*options.metresPerUnit > 0.0 && std::isfinite(*options.metresPerUnit)))
        throw std::invalid_argument("BvhReader: BvhReadOptions::metresPerUnit must be positive and finite");
    BvhParser parser(text, pathForErrors);
    Clip clip = parser.run(options);
    clip.motionPath = pathForErrors;
    return clip;
}

} // namespace motioncuts
