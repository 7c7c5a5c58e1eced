// SPDX-License-Identifier: MIT
#include "core/io/text_scanner.h"

#include "core/io/parse_error.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace motioncuts {

namespace {
constexpr std::string_view kBom = "\xEF\xBB\xBF";

inline char lower(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }
} // namespace

bool equalsIgnoringCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (lower(a[i]) != lower(b[i]))
            return false;
    return true;
}

std::string foldedCase(std::string_view text)
{
    std::string key(text);
    for (char& c : key)
        c = lower(c);
    return key;
}

TextScanner::TextScanner(std::string_view text, const std::string& path, std::string_view separators)
    : m_text(text)
    , m_path(path)
    , m_separators(separators)
{
    // find, not memchr: an empty file's text may have no bytes at all (a null data()).
    if (const size_t at = text.find('\0'); at != std::string_view::npos) {
        const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
        const size_t lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
        const size_t column = (lineStart == std::string_view::npos || at == 0) ? at + 1 : at - lineStart;
        throw ParseError(path, line, int(std::min<size_t>(column, 1u << 30)),
                         "binary data (NUL byte); expected a text file");
    }
    if (text.substr(0, kBom.size()) == kBom)
        m_next = kBom.size();
}

void TextScanner::failLongLine() const
{
    throw ParseError(m_path, m_lineNumber, 0, "line is longer than the 1 MiB limit; expected a text file with short lines");
}

bool TextScanner::nextContentLine()
{
    while (nextLine()) {
        if (!lineDone())
            return true;
    }
    return false;
}

void TextScanner::pushBack()
{
    // Re-reading the current line: rewind to where it started.
    m_next = m_lineStart;
    --m_lineNumber;
    m_line = {};
    m_cursor = 0;
}

bool TextScanner::lineDone()
{
    const size_t n = m_line.size();
    size_t i = m_cursor;
    while (i < n && isSeparator(m_line[i]))
        ++i;
    m_cursor = i;
    if (i < n && m_line[i] == '#')
        m_cursor = n;
    return m_cursor >= n;
}

std::string_view TextScanner::restOfLine()
{
    lineDone();
    std::string_view rest = m_line.substr(m_cursor);
    while (!rest.empty() && isSeparator(rest.back()))
        rest.remove_suffix(1);
    m_cursor = m_line.size();
    return rest;
}

int TextScanner::columnOf(std::string_view token) const
{
    if (token.data() < m_line.data() || token.data() > m_line.data() + m_line.size())
        return 0;
    return int(token.data() - m_line.data()) + 1;
}

void TextScanner::fail(const std::string& message, std::string_view token) const
{
    throw ParseError(m_path, m_lineNumber, token.data() ? columnOf(token) : 0, message);
}

std::string TextScanner::quote(std::string_view token)
{
    constexpr size_t kMax = 40;
    std::string text = "'";
    text += token.substr(0, kMax);
    if (token.size() > kMax)
        text += "...";
    return text + "'";
}

double TextScanner::toDouble(std::string_view token, std::string_view what, double maxMagnitude) const
{
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+') // from_chars rejects a leading '+'
        digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || end != digits.data() + digits.size() || ec == std::errc::invalid_argument)
        fail("expected a number for " + std::string(what) + ", found " + quote(token), token);
    if (ec == std::errc::result_out_of_range || !std::isfinite(value))
        fail(std::string(what) + " is " + quote(token) + "; expected a finite number", token);
    if (std::abs(value) > maxMagnitude)
        fail(std::string(what) + " is " + quote(token) + ", out of range (|value| must be <= "
                 + std::to_string(static_cast<long long>(maxMagnitude)) + ")",
             token);
    return value;
}

int TextScanner::toInt(std::string_view token, std::string_view what) const
{
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+')
        digits.remove_prefix(1);
    int value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || end != digits.data() + digits.size() || ec == std::errc::invalid_argument)
        fail("expected an integer for " + std::string(what) + ", found " + quote(token), token);
    if (ec == std::errc::result_out_of_range)
        fail(std::string(what) + " " + quote(token) + " is out of range", token);
    return value;
}

double TextScanner::nextDouble(std::string_view what, double maxMagnitude)
{
    const std::string_view token = nextToken();
    if (token.empty())
        fail("line ends early: expected a number for " + std::string(what), m_line.substr(m_line.size()));
    return toDouble(token, what, maxMagnitude);
}

int TextScanner::nextInt(std::string_view what)
{
    const std::string_view token = nextToken();
    if (token.empty())
        fail("line ends early: expected an integer for " + std::string(what), m_line.substr(m_line.size()));
    return toInt(token, what);
}

} // namespace motioncuts
