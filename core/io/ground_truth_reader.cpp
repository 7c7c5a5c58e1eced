// SPDX-License-Identifier: MIT
#include "core/io/ground_truth_reader.h"

#include "core/io/parse_error.h"
#include "core/io/text_file.h"
#include "core/io/text_scanner.h"

#include <algorithm>
#include <array>
#include <filesystem>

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

// Comma-separated fields of the scanner's current line (views into it, trimmed, quotes removed).
struct CsvFields {
    static constexpr size_t kMax = 8;
    std::array<std::string_view, kMax> field{};
    size_t count = 0;
    bool tooMany = false;
};

CsvFields splitCsv(std::string_view line)
{
    CsvFields out;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        std::string_view f = trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (f.size() >= 2 && f.front() == '"' && f.back() == '"')
            f = f.substr(1, f.size() - 2);
        if (out.count == CsvFields::kMax) {
            out.tooMany = true;
            break;
        }
        out.field[out.count++] = f;
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
    return out;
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

struct Row {
    std::string label;
    int a = 0, b = 0, c = 0;
    int line = 0;
};

void checkLabel(const TextScanner& scanner, std::string_view label, std::string_view where)
{
    if (label.empty())
        scanner.fail("missing label; expected " + std::string(where), label);
}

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

std::vector<GroundTruth> parseTableCsv(TextScanner& scanner)
{
    static constexpr std::array<std::string_view, 6> kHeader = {"trial", "row", "label", "frame_a", "frame_b", "frame_c"};
    const CsvFields header = splitCsv(scanner.line());
    if (header.count != kHeader.size() || header.tooMany)
        scanner.fail("expected the header trial,row,label,frame_a,frame_b,frame_c");
    for (size_t i = 0; i < kHeader.size(); ++i)
        if (!equalsIgnoringCase(header.field[i], kHeader[i]))
            scanner.fail("header column " + std::to_string(i + 1) + " is " + TextScanner::quote(header.field[i])
                             + "; expected " + std::string(kHeader[i]),
                         header.field[i]);

    std::vector<GroundTruth> trials;
    std::string trial;
    int headerLine = 0;
    std::vector<Row> rows;
    while (nextContent(scanner)) {
        const CsvFields f = splitCsv(scanner.line());
        if (f.count != kHeader.size() || f.tooMany)
            scanner.fail("row has " + std::string(f.tooMany ? "too many" : std::to_string(f.count)) + " fields; expected 6 ("
                         "trial,row,label,frame_a,frame_b,frame_c)");
        if (f.field[0].empty())
            scanner.fail("missing trial name", f.field[0]);
        if (f.field[0] != trial) {
            for (const GroundTruth& done : trials)
                if (done.trial == f.field[0])
                    scanner.fail("trial " + TextScanner::quote(f.field[0]) + " appears again after other trials; expected its rows together",
                                 f.field[0]);
            if (!trial.empty())
                trials.push_back(finishTrial(scanner.path(), trial, rows, headerLine));
            trial = std::string(f.field[0]);
            headerLine = scanner.lineNumber();
            rows.clear();
        }
        const int rowNumber = scanner.toInt(f.field[1], "row");
        if (rowNumber != int(rows.size()) + 1)
            scanner.fail("row number " + TextScanner::quote(f.field[1]) + " in trial " + trial + "; expected "
                             + std::to_string(rows.size() + 1),
                         f.field[1]);
        checkLabel(scanner, f.field[2], "a behaviour name in column 3");
        Row row;
        row.label = std::string(f.field[2]);
        row.a = frameField(scanner, f.field[3], "frame_a");
        row.b = frameField(scanner, f.field[4], "frame_b");
        row.c = frameField(scanner, f.field[5], "frame_c");
        row.line = scanner.lineNumber();
        rows.push_back(std::move(row));
    }
    if (trial.empty())
        throw ParseError(scanner.path(), scanner.lineNumber(), 0, "no rows after the header");
    trials.push_back(finishTrial(scanner.path(), trial, rows, headerLine));
    return trials;
}

void requireText(std::string_view text, const std::string& path)
{
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw ParseError(path, 0, 0, "empty file; expected ground truth");
}

enum class Format { AcaText, TableCsv, CutsCsv };

Format sniff(TextScanner& scanner)
{
    if (!nextContent(scanner))
        throw ParseError(scanner.path(), 0, 0, "empty file; expected ground truth");
    const CsvFields f = splitCsv(scanner.line());
    if (equalsIgnoringCase(f.field[0], "trial"))
        return Format::TableCsv;
    if (equalsIgnoringCase(f.field[0], "start_frame"))
        return Format::CutsCsv;
    scanner.pushBack();
    return Format::AcaText;
}

std::string normalisedTrial(std::string_view name)
{
    std::string out(trim(name));
    std::replace(out.begin(), out.end(), ' ', '_');
    return out;
}

GroundTruth parseCuts(TextScanner& scanner, const std::string& trialName)
{
    const CsvFields header = splitCsv(scanner.line());
    static constexpr std::array<std::string_view, 3> kHeader = {"start_frame", "end_frame", "label"};
    if (header.count != kHeader.size() || header.tooMany)
        scanner.fail("expected the header start_frame,end_frame,label");
    for (size_t i = 0; i < kHeader.size(); ++i)
        if (!equalsIgnoringCase(header.field[i], kHeader[i]))
            scanner.fail("header column " + std::to_string(i + 1) + " is " + TextScanner::quote(header.field[i])
                             + "; expected " + std::string(kHeader[i]),
                         header.field[i]);
    GroundTruth truth;
    truth.trial = trialName;
    while (nextContent(scanner)) {
        const CsvFields f = splitCsv(scanner.line());
        if (f.count != 3 || f.tooMany)
            scanner.fail("row has " + std::string(f.tooMany ? "too many" : std::to_string(f.count))
                         + " fields; expected 3 (start_frame,end_frame,label)");
        GroundTruthSegment segment;
        segment.firstFrame = frameField(scanner, f.field[0], "start_frame");
        segment.lastFrame = frameField(scanner, f.field[1], "end_frame");
        checkLabel(scanner, f.field[2], "a behaviour name in column 3");
        segment.label = std::string(f.field[2]);
        if (segment.lastFrame < segment.firstFrame)
            scanner.fail("end_frame " + std::to_string(segment.lastFrame) + " is before start_frame "
                             + std::to_string(segment.firstFrame),
                         f.field[1]);
        if (!truth.segments.empty()) {
            const int expected = truth.segments.back().lastFrame + 1;
            if (segment.firstFrame != expected)
                scanner.fail("start_frame " + std::to_string(segment.firstFrame) + " does not follow the previous row's end_frame "
                                 + std::to_string(expected - 1) + "; expected " + std::to_string(expected)
                                 + " (rows must be contiguous)",
                             f.field[0]);
            truth.cuts.push_back({segment.firstFrame, segment.firstFrame, segment.firstFrame});
        }
        truth.segments.push_back(std::move(segment));
    }
    if (truth.segments.empty())
        throw ParseError(scanner.path(), scanner.lineNumber(), 0, "no rows after the header");
    truth.frameCount = truth.segments.back().lastFrame - truth.segments.front().firstFrame + 1;
    return truth;
}

} // namespace

std::vector<GroundTruth> GroundTruthReader::readTable(const std::string& path)
{
    return parseTable(TextFile::read(path), path);
}

GroundTruth GroundTruthReader::readCutsCsv(const std::string& path)
{
    return parseCutsCsv(TextFile::read(path), path, std::filesystem::path(path).stem().string());
}

GroundTruth GroundTruthReader::read(const std::string& path, const std::string& trial)
{
    const std::string text = TextFile::read(path);
    TextScanner scanner(text, path);
    requireText(text, path);
    if (sniff(scanner) == Format::CutsCsv)
        return parseCutsCsv(text, path, trial.empty() ? std::filesystem::path(path).stem().string() : trial);
    return parse(text, path, trial);
}

std::vector<GroundTruth> GroundTruthReader::parseTable(std::string_view text, const std::string& path)
{
    requireText(text, path);
    TextScanner scanner(text, path);
    switch (sniff(scanner)) {
    case Format::TableCsv:
        return parseTableCsv(scanner);
    case Format::AcaText:
        return parseAcaText(scanner);
    case Format::CutsCsv:
        break;
    }
    scanner.fail("this is a plain cuts CSV (start_frame,end_frame,label); expected an ACA table");
}

GroundTruth GroundTruthReader::parseCutsCsv(std::string_view text, const std::string& path, const std::string& trialName)
{
    requireText(text, path);
    TextScanner scanner(text, path);
    if (sniff(scanner) != Format::CutsCsv)
        scanner.fail("expected the header start_frame,end_frame,label");
    return parseCuts(scanner, trialName);
}

GroundTruth GroundTruthReader::parse(std::string_view text, const std::string& path, const std::string& trial)
{
    requireText(text, path);
    {
        TextScanner scanner(text, path);
        if (sniff(scanner) == Format::CutsCsv)
            return parseCuts(scanner, trial);
    }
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
