// SPDX-License-Identifier: MIT
#include "core/io/ground_truth_reader.h"

#include "core/io/text_position.h"
#include "core/io/csv_reader.h"
#include "core/io/parse_error.h"
#include "core/io/text_file.h"
#include "core/io/text_scanner.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace motioncuts {

namespace {

constexpr int kMaxFrame = 100'000'000; // ~10 days at 120 fps: anything larger is corrupt

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

bool isBlankOrComment(std::string_view line)
{
    const std::string_view t = trim(line);
    return t.empty() || t.front() == '#';
}

// Reads the next line that holds something; false at the end.
bool nextContent(TextScanner& scanner)
{
    while (scanner.nextLine())
        if (!isBlankOrComment(scanner.line()))
            return true;
    return false;
}

int frameField(const TextScanner& scanner, std::string_view token, std::string_view what)
{
    if (token.empty())
        scanner.fail("missing " + std::string(what) + "; expected a frame number", token);
    const int value = scanner.toInt(token, what);
    if (value < 1 || value > kMaxFrame)
        scanner.fail(std::string(what) + " " + TextScanner::quote(token) + " is out of range; expected a frame number >= 1",
                     token);
    return value;
}

int csvInt(const CsvReader& csv, size_t i, std::string_view what)
{
    std::string_view digits = csv[i];
    if (!digits.empty() && digits.front() == '+')
        digits.remove_prefix(1);
    int value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || end != digits.data() + digits.size() || ec == std::errc::invalid_argument)
        csv.failAt(i, "expected an integer for " + std::string(what) + ", found " + TextScanner::quote(csv[i]));
    if (ec == std::errc::result_out_of_range)
        csv.failAt(i, std::string(what) + " " + TextScanner::quote(csv[i]) + " is out of range");
    return value;
}

int csvFrame(const CsvReader& csv, size_t i, std::string_view what)
{
    if (csv[i].empty())
        csv.failAt(i, "missing " + std::string(what) + "; expected a frame number");
    const int value = csvInt(csv, i, what);
    if (value < 1 || value > kMaxFrame)
        csv.failAt(i, std::string(what) + " " + TextScanner::quote(csv[i]) + " is out of range; expected a frame number >= 1");
    return value;
}

// The header row of a CSV format: exactly `names`, in order, any case.
template <size_t N>
void checkHeader(const CsvReader& csv, const std::array<std::string_view, N>& names, std::string_view spelled)
{
    if (csv.size() != N)
        csv.fail("expected the header " + std::string(spelled));
    for (size_t i = 0; i < N; ++i)
        if (!equalsIgnoringCase(csv[i], names[i]))
            csv.failAt(i, "header column " + std::to_string(i + 1) + " is " + TextScanner::quote(csv[i]) + "; expected "
                              + std::string(names[i]));
}

struct Row {
    std::string label;
    int a = 0, b = 0, c = 0;
    int line = 0;
};

GroundTruth finishTrial(const std::string& path, std::string trial, const std::vector<Row>& rows, int headerLine)
{
    if (rows.empty())
        throw ParseError(path, headerLine, 0, "trial " + trial + " has no rows; expected 'label a b c' rows");
    GroundTruth truth;
    truth.trial = std::move(trial);
    for (size_t m = 1; m < rows.size(); ++m)
        if (rows[m].b <= rows[m - 1].b)
            throw ParseError(path, rows[m].line, 0,
                             "boundary frame " + std::to_string(rows[m].b) + " is not after the previous row's "
                                 + std::to_string(rows[m - 1].b) + "; expected increasing frame_b");
    truth.frameCount = rows.back().b;
    int start = 1;
    for (size_t m = 0; m < rows.size(); ++m) {
        truth.segments.push_back({start, rows[m].b, rows[m].label});
        if (m + 1 < rows.size()) {
            GroundTruthCut cut;
            cut.frame = rows[m].b + 1;
            // Window as candidate first frames of the new segment: [a+1, c+1]. Rows that are
            // not monotone are widened to hold the cut, then kept inside the two segments.
            cut.windowFirst = std::clamp(std::min(rows[m].a, rows[m].b) + 1, start + 1, cut.frame);
            cut.windowLast = std::clamp(std::max(rows[m].c, rows[m].b) + 1, cut.frame, rows[m + 1].b);
            truth.cuts.push_back(cut);
        }
        start = rows[m].b + 1;
    }
    return truth;
}

std::vector<GroundTruth> parseAcaText(TextScanner& scanner)
{
    std::vector<GroundTruth> trials;
    std::string trial;
    int headerLine = 0;
    std::vector<Row> rows;
    while (nextContent(scanner)) {
        std::array<std::string_view, 5> tok{};
        size_t count = 0;
        for (std::string_view t = scanner.nextToken(); !t.empty(); t = scanner.nextToken()) {
            if (count == tok.size())
                scanner.fail("too many fields; expected a header '86 01' or a row 'label a b c'", t);
            tok[count++] = t;
        }
        if (count == 2) {
            // "86 01": a new trial.
            scanner.toInt(tok[0], "subject number");
            scanner.toInt(tok[1], "trial number");
            if (!trial.empty())
                trials.push_back(finishTrial(scanner.path(), trial, rows, headerLine));
            trial = std::string(tok[0]) + "_" + std::string(tok[1]);
            headerLine = scanner.lineNumber();
            rows.clear();
            continue;
        }
        if (count != 4)
            scanner.fail("expected a header '86 01' or a row 'label a b c', found " + std::to_string(count) + " fields",
                         tok[0]);
        if (trial.empty())
            scanner.fail("row before the first trial header; expected a line like '86 01'", tok[0]);
        Row row;
        row.label = std::string(tok[0]);
        row.a = frameField(scanner, tok[1], "frame a");
        row.b = frameField(scanner, tok[2], "frame b");
        row.c = frameField(scanner, tok[3], "frame c");
        row.line = scanner.lineNumber();
        rows.push_back(std::move(row));
    }
    if (trial.empty())
        throw ParseError(scanner.path(), scanner.lineNumber(), 0, "no trial header; expected a line like '86 01'");
    trials.push_back(finishTrial(scanner.path(), trial, rows, headerLine));
    return trials;
}

std::vector<GroundTruth> parseTableCsv(CsvReader& csv)
{
    static constexpr std::array<std::string_view, 6> kHeader = {"trial", "row", "label", "frame_a", "frame_b", "frame_c"};
    csv.next();
    checkHeader(csv, kHeader, "trial,row,label,frame_a,frame_b,frame_c");

    std::vector<GroundTruth> trials;
    std::string trial;
    int headerLine = 0;
    std::vector<Row> rows;
    while (csv.next()) {
        if (csv.size() != kHeader.size())
            csv.fail("row has " + std::to_string(csv.size()) + " fields; expected 6 (trial,row,label,frame_a,frame_b,frame_c)");
        if (csv[0].empty())
            csv.failAt(0, "missing trial name");
        if (csv[0] != trial) {
            for (const GroundTruth& done : trials)
                if (done.trial == csv[0])
                    csv.failAt(0, "trial " + TextScanner::quote(csv[0]) + " appears again after other trials; expected its rows together");
            if (!trial.empty())
                trials.push_back(finishTrial(csv.path(), trial, rows, headerLine));
            trial = std::string(csv[0]);
            headerLine = csv.line();
            rows.clear();
        }
        const int rowNumber = csvInt(csv, 1, "row");
        if (rowNumber != int(rows.size()) + 1)
            csv.failAt(1, "row number " + TextScanner::quote(csv[1]) + " in trial " + trial + "; expected "
                              + std::to_string(rows.size() + 1));
        if (csv[2].empty())
            csv.failAt(2, "missing label; expected a behaviour name in column 3");
        Row row;
        row.label = std::string(csv[2]);
        row.a = csvFrame(csv, 3, "frame_a");
        row.b = csvFrame(csv, 4, "frame_b");
        row.c = csvFrame(csv, 5, "frame_c");
        row.line = csv.line();
        rows.push_back(std::move(row));
    }
    if (trial.empty())
        throw ParseError(csv.path(), csv.line(), 0, "no rows after the header");
    trials.push_back(finishTrial(csv.path(), trial, rows, headerLine));
    return trials;
}

void requireText(std::string_view text, const std::string& path)
{
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw ParseError(path, 0, 0, "empty file; expected ground truth");
}

enum class Format { AcaText, TableCsv, CutsCsv, CutsJson };

// The format, from the first line that holds something (after a BOM, blanks and comments):
// '{' starts a JSON cut list; a CSV header's first column names a CSV form; anything else is
// the ACA text table.
Format sniff(std::string_view text, const std::string& path)
{
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    while (!text.empty()) {
        const size_t eol = text.find('\n');
        const std::string_view line = trim(text.substr(0, eol));
        text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
        if (line.empty() || line.front() == '#')
            continue;
        if (line.front() == '{')
            return Format::CutsJson;
        std::string_view first = trim(line.substr(0, line.find_first_of(", \t")));
        if (first.size() >= 2 && first.front() == '"' && first.back() == '"')
            first = first.substr(1, first.size() - 2);
        if (equalsIgnoringCase(first, "trial"))
            return Format::TableCsv;
        if (equalsIgnoringCase(first, "start_frame"))
            return Format::CutsCsv;
        return Format::AcaText;
    }
    throw ParseError(path, 0, 0, "empty file; expected ground truth");
}

std::string normalisedTrial(std::string_view name)
{
    std::string out(trim(name));
    std::replace(out.begin(), out.end(), ' ', '_');
    return out;
}

// Appends one segment of a cut list (CSV or JSON): rows must be contiguous. `fail(message,
// column)` reports at the segment; column 0 is start_frame, 1 end_frame.
template <typename Fail>
void appendCutSegment(GroundTruth& truth, GroundTruthSegment segment, const Fail& fail)
{
    if (segment.lastFrame < segment.firstFrame)
        fail("end_frame " + std::to_string(segment.lastFrame) + " is before start_frame " + std::to_string(segment.firstFrame),
             1);
    if (!truth.segments.empty()) {
        const int expected = truth.segments.back().lastFrame + 1;
        if (segment.firstFrame != expected)
            fail("start_frame " + std::to_string(segment.firstFrame) + " does not follow the previous row's end_frame "
                     + std::to_string(expected - 1) + "; expected " + std::to_string(expected) + " (rows must be contiguous)",
                 0);
        truth.cuts.push_back({segment.firstFrame, segment.firstFrame, segment.firstFrame});
    }
    truth.segments.push_back(std::move(segment));
}

void finishCutList(GroundTruth& truth, const std::string& path, int line)
{
    if (truth.segments.empty())
        throw ParseError(path, line, 0, "no segments; expected at least one start_frame,end_frame,label row");
    truth.frameCount = truth.segments.back().lastFrame - truth.segments.front().firstFrame + 1;
}

GroundTruth parseCutsRows(CsvReader& csv, const std::string& trialName)
{
    static constexpr std::array<std::string_view, 3> kHeader = {"start_frame", "end_frame", "label"};
    csv.next();
    checkHeader(csv, kHeader, "start_frame,end_frame,label");
    GroundTruth truth;
    truth.trial = trialName;
    while (csv.next()) {
        if (csv.size() != 3)
            csv.fail("row has " + std::to_string(csv.size()) + " fields; expected 3 (start_frame,end_frame,label)");
        GroundTruthSegment segment;
        segment.firstFrame = csvFrame(csv, 0, "start_frame");
        segment.lastFrame = csvFrame(csv, 1, "end_frame");
        // An empty label is allowed: the cut writers write one for an unnamed segment.
        segment.label = std::string(csv[2]);
        appendCutSegment(truth, std::move(segment), [&](const std::string& message, size_t field) { csv.failAt(field, message); });
    }
    finishCutList(truth, csv.path(), csv.line());
    return truth;
}

int jsonFrame(const nlohmann::json& segment, const char* key, const std::string& path, size_t index)
{
    const auto it = segment.find(key);
    const std::string where = "segment " + std::to_string(index + 1) + ": ";
    if (it == segment.end())
        throw ParseError(path, 0, 0, where + "missing \"" + key + "\"; expected a frame number");
    if (!it->is_number_integer() || it->get<long long>() < 1 || it->get<long long>() > kMaxFrame)
        throw ParseError(path, 0, 0, where + "\"" + key + "\" is " + it->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                                         + "; expected a frame number >= 1");
    return int(it->get<long long>());
}

// The JSON cut list `segment` writes: {..., "segments": [{"start_frame", "end_frame", "label"}, ...]}.
GroundTruth parseCutsJson(std::string_view text, const std::string& path, const std::string& trialName)
{
    nlohmann::json document;
    try {
        document = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based, the byte at which parsing failed.
        const auto [line, column] = lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
        const std::string what = e.what();
        const size_t colon = what.find(": ");
        throw ParseError(path, line, column, "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
    } catch (const nlohmann::json::exception& e) {
        // A number too large for a double ("number overflow parsing '1e999'") carries no
        // position: point at the number it names.
        std::string what = e.what();
        what = what.substr(what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2);
        const size_t open = what.find('\''), close = what.rfind('\'');
        const size_t at = open < close ? text.find(what.substr(open + 1, close - open - 1)) : std::string_view::npos;
        const auto [line, column] = at == std::string_view::npos ? std::pair{0, 0} : lineAndColumn(text, at);
        throw ParseError(path, line, column, "invalid JSON: " + what + "; expected a frame number");
    }
    const auto segments = document.is_object() ? document.find("segments") : document.end();
    if (!document.is_object() || segments == document.end() || !segments->is_array())
        throw ParseError(path, 0, 0, "JSON without a \"segments\" array; expected a cut list as motioncuts-cli segment writes it");
    GroundTruth truth;
    truth.trial = trialName;
    for (size_t i = 0; i < segments->size(); ++i) {
        const nlohmann::json& s = (*segments)[i];
        if (!s.is_object())
            throw ParseError(path, 0, 0, "segment " + std::to_string(i + 1) + " is not an object; expected {\"start_frame\": ..., \"end_frame\": ..., \"label\": ...}");
        GroundTruthSegment segment;
        segment.firstFrame = jsonFrame(s, "start_frame", path, i);
        segment.lastFrame = jsonFrame(s, "end_frame", path, i);
        if (const auto label = s.find("label"); label != s.end()) {
            if (!label->is_string())
                throw ParseError(path, 0, 0, "segment " + std::to_string(i + 1) + ": \"label\" is not a string");
            segment.label = label->get<std::string>();
        }
        appendCutSegment(truth, std::move(segment), [&](const std::string& message, size_t) {
            throw ParseError(path, 0, 0, "segment " + std::to_string(i + 1) + ": " + message);
        });
    }
    finishCutList(truth, path, 0);
    return truth;
}

std::string stemOf(const std::string& path) { return std::filesystem::path(path).stem().string(); }

} // namespace

std::vector<GroundTruth> GroundTruthReader::readTable(const std::string& path)
{
    return parseTable(TextFile::read(path), path);
}

GroundTruth GroundTruthReader::readCutsCsv(const std::string& path)
{
    return parseCutsCsv(TextFile::read(path), path, stemOf(path));
}

GroundTruth GroundTruthReader::readCuts(const std::string& path)
{
    return parseCuts(TextFile::read(path), path, stemOf(path));
}

GroundTruth GroundTruthReader::read(const std::string& path, const std::string& trial)
{
    const TextFile text = TextFile::read(path);
    requireText(text, path);
    const Format format = sniff(text, path);
    if (format == Format::CutsCsv || format == Format::CutsJson)
        return parseCuts(text, path, trial.empty() ? stemOf(path) : trial);
    return parse(text, path, trial);
}

std::vector<GroundTruth> GroundTruthReader::parseTable(std::string_view text, const std::string& path)
{
    requireText(text, path);
    switch (sniff(text, path)) {
    case Format::TableCsv: {
        CsvReader csv(text, path);
        return parseTableCsv(csv);
    }
    case Format::AcaText: {
        TextScanner scanner(text, path);
        return parseAcaText(scanner);
    }
    case Format::CutsCsv:
    case Format::CutsJson:
        break;
    }
    throw ParseError(path, 1, 0, "this is a cut list (start_frame,end_frame,label); expected an ACA table");
}

GroundTruth GroundTruthReader::parseCutsCsv(std::string_view text, const std::string& path, const std::string& trialName)
{
    requireText(text, path);
    if (sniff(text, path) != Format::CutsCsv)
        throw ParseError(path, 1, 0, "expected the header start_frame,end_frame,label");
    CsvReader csv(text, path);
    return parseCutsRows(csv, trialName);
}

GroundTruth GroundTruthReader::parseCuts(std::string_view text, const std::string& path, const std::string& trialName)
{
    requireText(text, path);
    switch (sniff(text, path)) {
    case Format::CutsCsv: {
        CsvReader csv(text, path);
        return parseCutsRows(csv, trialName);
    }
    case Format::CutsJson:
        return parseCutsJson(text, path, trialName);
    case Format::TableCsv:
    case Format::AcaText:
        break;
    }
    throw ParseError(path, 1, 0, "expected a cut list: the CSV header start_frame,end_frame,label or a JSON object");
}

GroundTruth GroundTruthReader::parse(std::string_view text, const std::string& path, const std::string& trial)
{
    requireText(text, path);
    const Format format = sniff(text, path);
    if (format == Format::CutsCsv || format == Format::CutsJson)
        return parseCuts(text, path, trial);
    std::vector<GroundTruth> trials = parseTable(text, path);
    const std::string wanted = normalisedTrial(trial);
    if (wanted.empty()) {
        if (trials.size() == 1)
            return std::move(trials.front());
        std::string names;
        for (size_t i = 0; i < trials.size() && i < 20; ++i)
            names += (i ? ", " : "") + trials[i].trial;
        throw ParseError(path, 0, 0,
                         "holds " + std::to_string(trials.size()) + " trials (" + names + "); choose one, e.g. --trial "
                             + trials.front().trial);
    }
    for (GroundTruth& truth : trials)
        if (equalsIgnoringCase(truth.trial, wanted))
            return std::move(truth);
    throw ParseError(path, 0, 0, "has no trial " + TextScanner::quote(wanted) + "; it holds "
                                     + std::to_string(trials.size()) + " trials, from " + trials.front().trial + " to "
                                     + trials.back().trial);
}

} // namespace motioncuts
