// SPDX-License-Identifier: MIT
#include "core/io/csv_writer.h"

namespace motioncuts {

namespace {
bool needsQuotes(std::string_view text)
{
    if (text.empty())
        return false;
    const auto blank = [](char c) { return c == ' ' || c == '\t'; };
    // A leading '#' is quoted too: at the start of a row CsvReader would take it for a comment.
    return text.find_first_of(",\"\r\n") != std::string_view::npos || blank(text.front()) || blank(text.back())
           || text.front() == '#';
}
} // namespace

std::string CsvWriter::field(std::string_view text)
{
    if (!needsQuotes(text))
        return std::string(text);
    std::string quoted;
    quoted.reserve(text.size() + 2);
    quoted += '"';
    for (char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

void CsvWriter::separate()
{
    if (m_rowStarted)
        m_text += ',';
    m_rowStarted = true;
}

CsvWriter& CsvWriter::add(std::string_view text)
{
    separate();
    if (needsQuotes(text))
        m_text += field(text);
    else
        m_text += text;
    return *this;
}

CsvWriter& CsvWriter::add(long long value)
{
    return addRaw(std::to_string(value));
}

CsvWriter& CsvWriter::addRaw(std::string_view text)
{
    separate();
    m_text += text;
    return *this;
}

void CsvWriter::endRow()
{
    m_text += '\n';
    m_rowStarted = false;
}

} // namespace motioncuts
