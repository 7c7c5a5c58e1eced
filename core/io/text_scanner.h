// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace motioncuts {

/// Line-by-line, token-by-token view of a text file held in memory; shared by the ASF, AMC
/// and ground-truth readers. It never allocates per line: lines and tokens are views into
/// the caller's text, which must outlive the scanner.
///
/// Handles a UTF-8 BOM, LF and CRLF, tabs, and `#` comments (a token starting with '#'
/// ends the line). Rejects NUL bytes (binary files) and lines longer than kMaxLineBytes.
/// All errors are ParseError naming the path, the line and, where known, the column.
class TextScanner {
public:
    static constexpr size_t kMaxLineBytes = size_t(1) << 20; // 1 MiB

    /// `separators` are the characters besides space, tab, CR, VT and FF that split tokens
    /// (the ASF uses "()," for `limits (-10 170)`; CSV uses ",").
    TextScanner(std::string_view text, const std::string& path, std::string_view separators = {});

    /// Moves to the next line. False at the end of the text.
    bool nextLine();
    /// Like nextLine() but skips lines that hold no token (blank or comment-only).
    bool nextContentLine();
    /// Steps back so the next nextLine() returns the current line again (one level only).
    void pushBack();

    std::string_view line() const { return m_line; } ///< the current line without CR/LF
    int lineNumber() const { return m_lineNumber; }  ///< 1-based
    bool atEnd() const { return m_next >= m_text.size(); }

    /// Next token of the current line; empty at the end of the line or at a comment.
    std::string_view nextToken();
    /// True when no token is left on the current line.
    bool lineDone();
    /// Rest of the current line after the tokens taken so far, trimmed.
    std::string_view restOfLine();

    /// 1-based column of `token`, which must be a view into the current line.
    int columnOf(std::string_view token) const;

    const std::string& path() const { return m_path; }

    /// Throws ParseError at the current line (and at `token`'s column when it is a view into
    /// the current line).
    [[noreturn]] void fail(const std::string& message, std::string_view token = {}) const;

    /// `token` as a finite double with |v| <= maxMagnitude; otherwise fails naming `what`.
    double toDouble(std::string_view token, std::string_view what, double maxMagnitude = 1e6) const;
    /// `token` as an int; otherwise fails naming `what`.
    int toInt(std::string_view token, std::string_view what) const;
    /// Next token as a double / int; fails when the line ends first.
    double nextDouble(std::string_view what, double maxMagnitude = 1e6);
    int nextInt(std::string_view what);

    /// Truncates `token` for quoting in a message (long garbage must not flood the error).
    static std::string quote(std::string_view token);

    /// Space, tab, CR, VT, FF.
    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

    /// Fast exact path for short decimals ("-88.1261", "1.39149e-015"): at most 19 digits whose
    /// value is <= 2^53 with a power of ten within 1e±22, so one IEEE multiply or divide of exact
    /// operands gives the correctly rounded double (Clinger's fast path), bit-identical to
    /// std::from_chars. Returns false, touching nothing, for anything else (callers then use
    /// from_chars / toDouble). On success `stop` is just past the number.
    static bool parseShortDecimal(const char* first, const char* last, double& value, const char*& stop);

private:
    [[noreturn]] void failLongLine() const;

    bool isSeparator(char c) const
    {
        return isSpace(c) || (!m_separators.empty() && m_separators.find(c) != std::string_view::npos);
    }

    std::string_view m_text;
    std::string m_path;
    std::string_view m_separators;
    size_t m_next = 0;      // offset of the line after the current one
    size_t m_lineStart = 0; // offset of the current line
    std::string_view m_line;
    size_t m_cursor = 0; // offset of the next token within m_line
    int m_lineNumber = 0;
};

inline bool TextScanner::parseShortDecimal(const char* first, const char* last, double& value, const char*& stop)
{
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* p = first;
    bool negative = false;
    if (p < last && (*p == '-' || *p == '+')) {
        negative = *p == '-';
        ++p;
    }
    // Digit and exponent counts from the pointers, after the loops: per digit only the
    // multiply-add (wraps past 19 digits, which are then refused).
    std::uint64_t mantissa = 0;
    const char* const integerBegin = p;
    while (p < last && unsigned(*p - '0') < 10u)
        mantissa = mantissa * 10 + unsigned(*p++ - '0');
    std::ptrdiff_t digits = p - integerBegin, fraction = 0;
    if (p < last && *p == '.') {
        const char* const fractionBegin = ++p;
        while (p < last && unsigned(*p - '0') < 10u)
            mantissa = mantissa * 10 + unsigned(*p++ - '0');
        fraction = p - fractionBegin;
        digits += fraction;
    }
    if (digits == 0 || digits > 19)
        return false;
    int exponent = -int(fraction);
    if (p < last && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        bool negativeExponent = false;
        if (q < last && (*q == '-' || *q == '+')) {
            negativeExponent = *q == '-';
            ++q;
        }
        int e = 0, expDigits = 0;
        while (q < last && unsigned(*q - '0') < 10u && expDigits < 6) {
            e = e * 10 + (*q - '0');
            ++expDigits;
            ++q;
        }
        if (expDigits == 0 || (q < last && unsigned(*q - '0') < 10u))
            return false;
        exponent += negativeExponent ? -e : e;
        p = q;
    }
    if (mantissa > (std::uint64_t(1) << 53) || exponent < -22 || exponent > 22)
        return false;
    double v = double(mantissa);
    v = exponent < 0 ? v / kPow10[-exponent] : v * kPow10[exponent];
    value = negative ? -v : v;
    stop = p;
    return true;
}

// Inline: the AMC reader calls these once per line (~130k lines for 86_01).
inline bool TextScanner::nextLine()
{
    if (m_next >= m_text.size()) {
        m_line = {};
        m_cursor = 0;
        return false;
    }
    m_lineStart = m_next;
    ++m_lineNumber;
    const size_t remaining = m_text.size() - m_next;
    // Look no further than the limit (+ CR LF): a 50 MB line costs 1 MiB of scanning, not 50.
    const size_t window = remaining < kMaxLineBytes + 2 ? remaining : kMaxLineBytes + 2;
    const char* begin = m_text.data() + m_next;
    const char* eol = static_cast<const char*>(std::memchr(begin, '\n', window));
    if (!eol && remaining > window)
        failLongLine();
    size_t length = eol ? size_t(eol - begin) : remaining;
    m_next += eol ? length + 1 : length;
    if (length > 0 && begin[length - 1] == '\r')
        --length;
    if (length > kMaxLineBytes)
        failLongLine();
    m_line = std::string_view(begin, length);
    m_cursor = 0;
    return true;
}

inline std::string_view TextScanner::nextToken()
{
    const size_t n = m_line.size();
    size_t i = m_cursor;
    while (i < n && isSeparator(m_line[i]))
        ++i;
    if (i >= n || m_line[i] == '#') {
        m_cursor = n;
        return {};
    }
    const size_t start = i;
    while (i < n && !isSeparator(m_line[i]))
        ++i;
    m_cursor = i;
    return m_line.substr(start, i - start);
}

/// ASCII case-insensitive equality (keywords and bone names).
bool equalsIgnoringCase(std::string_view a, std::string_view b);

/// `text` with ASCII letters lower-cased: the key under which readers look names up.
std::string foldedCase(std::string_view text);

} // namespace motioncuts
