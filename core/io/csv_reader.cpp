// SPDX-License-Identifier: MIT
#include "core/io/csv_reader.h"

#include "core/io/parse_error.h"

#include <cstring>

namespace motioncuts {

namespace {
bool isBlank(char c) { return c == ' ' || c == '\t'; }
} // namespace

CsvReader::CsvReader(std::string_view text, std::string path, CsvReadOptions options)
    : m_text(text)
    , m_path(std::move(path))
    , m_options(options)
{
    if (m_text.substr(0, 3) == "\xEF\xBB\xBF")
        m_pos = m_lineStart = 3;
}

std::string_view CsvReader::field(size_t i) const
{
    const Field& f = m_fields.at(i);
    return f.inBuffer ? std::string_view(m_buffer).substr(f.offset, f.size) : m_text.substr(f.offset, f.size);
}

void CsvReader::fail(const std::string& message) const
{
    throw ParseError(m_path, m_recordLine, 0, message);
}

void CsvReader::failAt(size_t i, const std::string& message) const
{
    throw ParseError(m_path, lineOf(i), columnOf(i), message);
}

void CsvReader::failAtOffset(size_t offset, const std::string& message) const
{
    throw ParseError(m_path, m_line, columnAt(offset), message);
}

// Skips one blank or comment line at m_pos; false when the line is a record.
bool CsvReader::skipIgnoredLine()
{
    const size_t n = m_text.size();
    size_t p = m_pos;
    while (p < n && isBlank(m_text[p]))
        ++p;
    const bool blank = p >= n || m_text[p] == '\n' || (m_text[p] == '\r' && (p + 1 >= n || m_text[p + 1] == '\n'));
    const bool comment = m_options.comment != '\0' && p < n && m_text[p] == m_options.comment;
    if (!(blank && m_options.skipBlankLines) && !comment)
        return false;
    const void* eol = p < n ? std::memchr(m_text.data() + p, '\n', n - p) : nullptr;
    if (!eol) {
        m_pos = n;
        return true;
    }
    m_pos = size_t(static_cast<const char*>(eol) - m_text.data()) + 1;
    m_lineStart = m_pos;
    ++m_line;
    return true;
}

bool CsvReader::next()
{
    m_fields.clear();
    m_buffer.clear();
    while (m_pos < m_text.size()) {
        if (skipIgnoredLine())
            continue;
        readRecord();
        return true;
    }
    return false;
}

void CsvReader::readRecord()
{
    const size_t n = m_text.size();
    m_recordLine = m_line;
    for (;;) {
        if (m_fields.size() == kMaxFields)
            failAtOffset(m_pos, "more than " + std::to_string(kMaxFields) + " fields in one record; expected a short CSV row");
        Field field;
        size_t q = m_pos;
        while (q < n && isBlank(m_text[q]))
            ++q;
        const size_t end = q < n && m_text[q] == '"' ? readQuoted(q, field) : readUnquoted(m_pos, field);
        m_fields.push_back(field);
        if (end >= n) {
            m_pos = n;
            return;
        }
        if (m_text[end] == ',') {
            m_pos = end + 1;
            continue;
        }
        // readQuoted/readUnquoted stop only at ',', '\n' or "\r\n".
        m_pos = end + (m_text[end] == '\r' ? 2 : 1);
        m_lineStart = m_pos;
        ++m_line;
        return;
    }
}

// The field whose opening quote is at `quote`; returns the offset just after it (and blanks).
size_t CsvReader::readQuoted(size_t quote, Field& field)
{
    const size_t n = m_text.size();
    field.quoted = true;
    field.line = m_line;
    field.column = columnAt(quote);
    const size_t start = quote + 1;
    bool doubled = false;
    size_t i = start;
    for (;;) {
        // Jump to the next byte that matters: a quote, a line break (to count lines) or NUL.
        while (i < n && m_text[i] != '"' && m_text[i] != '\n' && m_text[i] != '\0')
            ++i;
        if (i >= n)
            throw ParseError(m_path, field.line, field.column,
                             "unterminated quoted field; expected a closing '\"' before the end of the file");
        if (m_text[i] == '\0')
            failAtOffset(i, "binary data (NUL byte); expected a text file");
        if (m_text[i] == '\n') {
            ++m_line;
            m_lineStart = ++i;
            continue;
        }
        if (i + 1 < n && m_text[i + 1] == '"') {
            doubled = true;
            i += 2;
            continue;
        }
        break;
    }
    if (doubled) {
        field.inBuffer = true;
        field.offset = m_buffer.size();
        for (size_t k = start; k < i; ++k) {
            m_buffer += m_text[k];
            if (m_text[k] == '"')
                ++k; // the second quote of a pair
        }
        field.size = m_buffer.size() - field.offset;
    } else {
        field.offset = start;
        field.size = i - start;
    }
    size_t after = i + 1;
    while (after < n && isBlank(m_text[after]))
        ++after;
    const bool atEnd = after >= n || m_text[after] == ',' || m_text[after] == '\n'
                       || (m_text[after] == '\r' && (after + 1 >= n || m_text[after + 1] == '\n'));
    if (!atEnd)
        failAtOffset(after, "unexpected '" + std::string(1, m_text[after])
                                + "' after the closing quote of a field; expected a comma or the end of the line"
                                  " (a quote inside a quoted field is written \"\")");
    if (after + 1 == n && m_text[after] == '\r')
        return n; // a lone CR at the very end
    return after;
}

// The unquoted field starting at `start`; returns the offset of the ',' or line break after it.
size_t CsvReader::readUnquoted(size_t start, Field& field)
{
    const size_t n = m_text.size();
    size_t i = start;
    while (i < n && m_text[i] != ',' && m_text[i] != '\n' && m_text[i] != '\0')
        ++i;
    if (i < n && m_text[i] == '\0')
        failAtOffset(i, "binary data (NUL byte); expected a text file");
    size_t stop = i;
    size_t end = i;
    if (end > start && m_text[end - 1] == '\r' && (i >= n || m_text[i] == '\n')) {
        --end; // CRLF
        if (i < n)
            stop = end;
    }
    size_t first = start;
    if (m_options.trimUnquoted) {
        while (first < end && isBlank(m_text[first]))
            ++first;
        while (end > first && isBlank(m_text[end - 1]))
            --end;
    }
    field.offset = first;
    field.size = end - first;
    field.line = m_line;
    field.column = columnAt(first);
    return stop;
}

} // namespace motioncuts
