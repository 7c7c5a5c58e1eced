// SPDX-License-Identifier: MIT
#include "core/library/library_file.h"

#include "core/io/text_position.h"
#include "core/engine/result_export.h"
#include "core/io/atomic_file_writer.h"
#include "core/io/parse_error.h"
#include "core/io/text_file.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace motioncuts {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormatName = "motioncuts-library";

// ---- Writing -------------------------------------------------------------------------------

Json paramsJson(const SegmentationParams& params)
{
    // describeParams is the one serialisation of the parameters (segment, batch, library).
    Json object = Json::object();
    for (const auto& [key, value] : describeParams(params))
        object[key] = Json::parse(value);
    return object;
}

Json numberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json clipJson(const LibraryClipState& clip)
{
    Json object = Json::object();
    object["path"] = clip.relativePath;
    object["size"] = clip.fileSize;
    object["modified_ns"] = clip.modifiedNanoseconds;
    object["frames"] = clip.frames;
    object["first_frame"] = clip.firstFrame;
    object["fps"] = numberOrNull(clip.fps);
    object["skeleton"] = clip.skeletonName;
    object["status"] = libraryClipStatusName(clip.status);
    object["error"] = clip.error;
    object["cuts"] = clip.cuts;
    object["labels"] = clip.labels;
    object["names"] = clip.names;
    object["params"] = clip.params ? paramsJson(*clip.params) : Json(nullptr);
    object["ncut"] = numberOrNull(clip.ncutValue);
    return object;
}

// ---- Reading: JSON with the place of every value -------------------------------------------

// Reads the text for nlohmann's parser and tells, through `position`, how far it has read,
// so the parse callback knows where each value ends (nlohmann 3.11 keeps no positions).
class CountingIterator {
public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    CountingIterator(const char* at, const char** position)
        : m_at(at)
        , m_position(position)
    {
    }
    reference operator*() const { return *m_at; }
    CountingIterator& operator++()
    {
        *m_position = ++m_at;
        return *this;
    }
    CountingIterator operator++(int)
    {
        CountingIterator before = *this;
        ++*this;
        return before;
    }
    bool operator==(const CountingIterator& other) const { return m_at == other.m_at; }

private:
    const char* m_at;
    const char** m_position;
};

std::string pointerToken(const std::string& key)
{
    std::string token;
    for (char c : key)
        token += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return token;
}

class LocatedJson {
public:
    LocatedJson(std::string_view text, std::string path)
        : m_text(text)
        , m_path(std::move(path))
    {
        const char* position = text.data();
        struct Level {
            bool array = false;
            size_t index = 0;
            std::string key;
        };
        std::vector<Level> levels;
        auto pointer = [&] {
            std::string p;
            for (const Level& level : levels)
                p += "/" + (level.array ? std::to_string(level.index) : pointerToken(level.key));
            return p;
        };
        // The last byte read belongs to the value just parsed (or is the one byte a number
        // needs to see where it ends, which is on the same line).
        auto record = [&] { m_offsets[pointer()] = size_t(position - text.data()) - (position > text.data() ? 1 : 0); };
        auto next = [&] {
            if (!levels.empty() && levels.back().array)
                ++levels.back().index;
        };
        const Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
            switch (event) {
            case Json::parse_event_t::key:
                levels.back().key = parsed.get<std::string>();
                break;
            case Json::parse_event_t::object_start:
            case Json::parse_event_t::array_start:
                record();
                levels.push_back({event == Json::parse_event_t::array_start, 0, {}});
                break;
            case Json::parse_event_t::object_end:
            case Json::parse_event_t::array_end:
                levels.pop_back();
                next();
                break;
            case Json::parse_event_t::value:
                record();
                next();
                break;
            }
            return true;
        };
        try {
            m_root = Json::parse(CountingIterator(text.data(), &position),
                                 CountingIterator(text.data() + text.size(), &position), callback);
        } catch (const Json::parse_error& e) {
            // e.byte is 1-based, the byte at which parsing failed.
            const auto [line, column] = lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
            const std::string what = e.what();
            const size_t colon = what.find(": ");
            throw ParseError(m_path, line, column,
                             "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2))
                                 + "; expected a MotionCuts library file");
        } catch (const Json::exception& e) {
            // e.g. a number too large for a double: it carries no position, the reading does.
            const auto [line, column] = lineAndColumn(text, size_t(position - text.data()));
            std::string what = e.what();
            what = what.substr(what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2);
            throw ParseError(m_path, line, column, "invalid JSON: " + what);
        }
    }

    const Json& root() const { return m_root; }

    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const
    {
        const auto it = m_offsets.find(pointer);
        if (it == m_offsets.end())
            throw ParseError(m_path, 0, 0, message);
        const auto [line, column] = lineAndColumn(m_text, it->second);
        throw ParseError(m_path, line, column, message);
    }

private:
    std::string_view m_text;
    std::string m_path;
    Json m_root;
    std::map<std::string, size_t> m_offsets; // JSON pointer -> byte offset of the value's end
};

// One object of the file, with its place, for reading typed members.
class ObjectReader {
public:
    ObjectReader(const LocatedJson& document, const Json& object, std::string pointer, std::string what)
        : m_document(document)
        , m_object(object)
        , m_pointer(std::move(pointer))
        , m_what(std::move(what))
    {
        if (!object.is_object())
            m_document.fail(m_pointer, m_what + " is " + typeOf(object) + "; expected an object {...}");
    }

    bool has(const char* key) const { return m_object.contains(key) && !m_object.at(key).is_null(); }

    const Json& member(const char* key, const char* expected) const
    {
        const auto it = m_object.find(key);
        if (it == m_object.end())
            m_document.fail(m_pointer, m_what + " has no \"" + key + "\"; expected " + expected);
        return *it;
    }

    std::string pointerOf(const char* key) const { return m_pointer + "/" + pointerToken(key); }

    [[noreturn]] void failAt(const char* key, const std::string& message) const
    {
        m_document.fail(pointerOf(key), m_what + ": \"" + key + "\" " + message);
    }

    std::string string(const char* key) const
    {
        const Json& value = member(key, "a string");
        if (!value.is_string())
            failAt(key, "is " + typeOf(value) + "; expected a string");
        return value.get<std::string>();
    }

    std::string optionalString(const char* key) const { return has(key) ? string(key) : std::string(); }

    long long integer(const char* key, long long low, long long high) const
    {
        const std::string expected = "an integer from " + std::to_string(low) + " to " + std::to_string(high);
        const Json& value = member(key, expected.c_str());
        if (!value.is_number_integer())
            failAt(key, "is " + typeOf(value) + "; expected " + expected);
        if (value.is_number_unsigned() && value.get<unsigned long long>() > (unsigned long long)(high))
            failAt(key, "is " + value.dump() + "; expected " + expected);
        const long long v = value.get<long long>();
        if (v < low || v > high)
            failAt(key, "is " + value.dump() + "; expected " + expected);
        return v;
    }

    /// A number >= `low` (> `low` when `strict`); null reads as NaN when `nullable`.
    double number(const char* key, double low, bool strict, bool nullable = false) const
    {
        const std::string expected = std::string("a number ") + (strict ? "> " : ">= ") + shortest(low);
        const Json& value = member(key, expected.c_str());
        if (nullable && value.is_null())
            return std::numeric_limits<double>::quiet_NaN();
        if (!value.is_number())
            failAt(key, "is " + typeOf(value) + "; expected " + expected);
        const double v = value.get<double>();
        if (strict ? !(v > low) : !(v >= low))
            failAt(key, "is " + value.dump() + "; expected " + expected);
        return v;
    }

    bool boolean(const char* key) const
    {
        const Json& value = member(key, "true or false");
        if (!value.is_boolean())
            failAt(key, "is " + typeOf(value) + "; expected true or false");
        return value.get<bool>();
    }

    const Json& array(const char* key) const
    {
        const Json& value = member(key, "an array [...]");
        if (!value.is_array())
            failAt(key, "is " + typeOf(value) + "; expected an array [...]");
        return value;
    }

    std::vector<int> integers(const char* key, int low) const
    {
        const Json& values = array(key);
        std::vector<int> out;
        for (size_t i = 0; i < values.size(); ++i) {
            const Json& v = values[i];
            if (!v.is_number_integer() || v.get<long long>() < low || v.get<long long>() > std::numeric_limits<int>::max())
                m_document.fail(pointerOf(key) + "/" + std::to_string(i),
                                m_what + ": \"" + key + "\" item " + std::to_string(i + 1) + " is " + v.dump()
                                    + "; expected an integer >= " + std::to_string(low));
            out.push_back(int(v.get<long long>()));
        }
        return out;
    }

    const LocatedJson& document() const { return m_document; }
    const std::string& pointer() const { return m_pointer; }
    const std::string& what() const { return m_what; }

    static std::string typeOf(const Json& value)
    {
        if (value.is_null())
            return "null";
        if (value.is_string())
            return "a string " + value.dump(-1, ' ', false, Json::error_handler_t::replace);
        if (value.is_object())
            return "an object";
        if (value.is_array())
            return "an array";
        return value.dump();
    }

private:
    static std::string shortest(double v)
    {
        std::string text = std::to_string(v);
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.')
            text.pop_back();
        return text;
    }

    const LocatedJson& m_document;
    const Json& m_object;
    std::string m_pointer;
    std::string m_what;
};

SegmentationParams readParams(const ObjectReader& clip)
{
    const ObjectReader p(clip.document(), clip.member("params", "an object of segmentation parameters"),
                         clip.pointerOf("params"), clip.what() + " params");
    SegmentationParams params;
    const std::string method = p.string("method");
    const auto m = methodFromName(method);
    if (!m)
        p.failAt("method", "is \"" + method + "\"; expected spectral, exact, pca, ppca or gmm");
    params.method = *m;
    const std::string features = p.string("features");
    const auto f = featureSetFromName(features);
    if (!f)
        p.failAt("features", "is \"" + features + "\"; expected root-distances, joint-angles, quaternions or windowed");
    params.featureSet = *f;
    params.workingFps = p.number("working_fps", 0.0, true);
    params.sigmaFrames = p.number("sigma_frames", 0.0, true);
    params.k = int(p.integer("k", 1, 1'000'000));
    params.autoSigma = p.boolean("auto_sigma");
    params.autoK = p.boolean("auto_k");
    params.minSegmentSeconds = p.number("min_segment_seconds", 0.0, false);
    params.featureWindowSeconds = p.number("feature_window_seconds", 0.0, true);
    params.refineCuts = p.boolean("refine_cuts");
    params.behaviours = int(p.integer("behaviours_requested", 0, 1'000'000));
    return params; // sigma_seconds is derived from sigma_frames and working_fps
}

LibraryClipState readClip(const LocatedJson& document, const Json& value, const std::string& pointer, size_t index)
{
    const ObjectReader c(document, value, pointer, "clip " + std::to_string(index + 1));
    LibraryClipState clip;
    clip.relativePath = c.string("path");
    if (clip.relativePath.empty())
        c.failAt("path", "is empty; expected the clip's path relative to the library folder");
    const ObjectReader named(document, value, pointer, "clip " + std::to_string(index + 1) + " (" + clip.relativePath + ")");
    clip.fileSize = std::uintmax_t(named.integer("size", 0, std::numeric_limits<long long>::max()));
    clip.modifiedNanoseconds = named.integer("modified_ns", std::numeric_limits<long long>::min(),
                                             std::numeric_limits<long long>::max());
    clip.frames = int(named.integer("frames", 0, std::numeric_limits<int>::max()));
    clip.firstFrame = int(named.integer("first_frame", 0, std::numeric_limits<int>::max() / 2));
    clip.fps = named.number("fps", 0.0, false, true);
    clip.skeletonName = named.string("skeleton");
    const std::string status = named.string("status");
    const auto s = libraryClipStatusFromName(status);
    if (!s)
        named.failAt("status", "is \"" + status + "\"; expected new, segmented, hand-edited or error");
    clip.status = *s;
    clip.error = named.optionalString("error");
    clip.cuts = named.integers("cuts", 0);
    const int last = clip.firstFrame + clip.frames - 1;
    for (size_t i = 0; i < clip.cuts.size(); ++i) {
        const int previous = i ? clip.cuts[i - 1] : clip.firstFrame;
        if (clip.cuts[i] <= previous || clip.cuts[i] > last)
            document.fail(named.pointerOf("cuts") + "/" + std::to_string(i),
                          named.what() + ": cut " + std::to_string(i + 1) + " is frame " + std::to_string(clip.cuts[i])
                              + "; expected a frame after " + std::to_string(previous) + " and at most "
                              + std::to_string(last) + " (cuts increase inside the clip)");
    }
    const size_t segments = clip.cuts.size() + 1;
    clip.labels = named.integers("labels", 0);
    if (!clip.labels.empty() && clip.labels.size() != segments)
        named.failAt("labels", "holds " + std::to_string(clip.labels.size()) + " labels; expected one per segment ("
                                   + std::to_string(segments) + ") or none");
    const Json& names = named.array("names");
    for (size_t i = 0; i < names.size(); ++i) {
        if (!names[i].is_string())
            document.fail(named.pointerOf("names") + "/" + std::to_string(i),
                          named.what() + ": name " + std::to_string(i + 1) + " is " + ObjectReader::typeOf(names[i])
                              + "; expected a string");
        clip.names.push_back(names[i].get<std::string>());
    }
    if (!clip.names.empty() && clip.names.size() != segments)
        named.failAt("names", "holds " + std::to_string(clip.names.size()) + " names; expected one per segment ("
                                  + std::to_string(segments) + ") or none");
    if (named.has("params"))
        clip.params = readParams(named);
    clip.ncutValue = named.has("ncut") ? named.number("ncut", 0.0, false) : 0.0;
    return clip;
}

} // namespace

std::string LibraryFile::format(const LibraryState& state)
{
    Json document = Json::object();
    document["format"] = kFormatName;
    document["version"] = state.formatVersion;
    document["folder"] = state.folder;
    Json behaviours = Json::array();
    for (const auto& [label, name] : state.behaviours)
        behaviours.push_back(Json{{"label", label}, {"name", name}});
    document["behaviours"] = std::move(behaviours);
    Json clips = Json::array();
    for (const LibraryClipState& clip : state.clips)
        clips.push_back(clipJson(clip));
    document["clips"] = std::move(clips);
    return document.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void LibraryFile::write(const std::filesystem::path& path, const LibraryState& state, const WriteOptions& options)
{
    AtomicFileWriter::writeFile(path, format(state), options.overwrite);
}

LibraryState LibraryFile::read(const std::filesystem::path& path)
{
    return parse(TextFile::read(path.string()), path.string());
}

LibraryState LibraryFile::parse(std::string_view text, const std::string& pathForErrors)
{
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw ParseError(pathForErrors, 0, 0, "empty file; expected a MotionCuts library file (JSON)");
    const LocatedJson document(text, pathForErrors);
    const ObjectReader top(document, document.root(), "", "the library");
    const Json& format = top.member("format", "\"motioncuts-library\"");
    if (format != kFormatName)
        top.failAt("format", "is " + ObjectReader::typeOf(format) + "; expected \"motioncuts-library\"");
    LibraryState state;
    state.formatVersion = int(top.integer("version", 1, std::numeric_limits<int>::max()));
    if (state.formatVersion > LibraryState::kFormatVersion)
        top.failAt("version", "is " + std::to_string(state.formatVersion) + ", written by a newer MotionCuts; expected "
                                  + std::to_string(LibraryState::kFormatVersion));
    state.folder = top.string("folder");

    const Json& behaviours = top.array("behaviours");
    for (size_t i = 0; i < behaviours.size(); ++i) {
        const std::string pointer = top.pointerOf("behaviours") + "/" + std::to_string(i);
        const ObjectReader b(document, behaviours[i], pointer, "behaviour " + std::to_string(i + 1));
        const int label = int(b.integer("label", 0, std::numeric_limits<int>::max()));
        if (!state.behaviours.emplace(label, b.string("name")).second)
            b.failAt("label", "is " + std::to_string(label) + " again; expected each label once");
    }

    const Json& clips = top.array("clips");
    std::set<std::string> paths;
    for (size_t i = 0; i < clips.size(); ++i) {
        const std::string pointer = top.pointerOf("clips") + "/" + std::to_string(i);
        LibraryClipState clip = readClip(document, clips[i], pointer, i);
        if (!paths.insert(clip.relativePath).second)
            document.fail(pointer + "/path", "clip " + std::to_string(i + 1) + ": \"" + clip.relativePath
                                                 + "\" is listed twice; expected each clip once");
        state.clips.push_back(std::move(clip));
    }
    std::sort(state.clips.begin(), state.clips.end(),
              [](const LibraryClipState& a, const LibraryClipState& b) { return a.relativePath < b.relativePath; });
    return state;
}

} // namespace motioncuts
