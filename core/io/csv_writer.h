// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

namespace motioncuts {

/// Builds CSV text (RFC 4180) row by row, for every CSV the project writes.
/// A field is quoted when it holds a comma, a double quote, CR or LF, or starts or ends with
/// a space or tab (which CsvReader would otherwise trim), or starts with '#' (a comment at the
/// start of a row for CsvReader); quotes inside are doubled. Other
/// bytes, including non-ASCII and invalid UTF-8, pass through unchanged. Rows end in LF
/// (RFC 4180 allows readers both; every CSV reader we know of, and CsvReader, accepts LF).
class CsvWriter {
public:
    /// `text` as one CSV field: unchanged, or quoted with its quotes doubled.
    static std::string field(std::string_view text);

    /// Appends one field to the current row (quoted when needed).
    CsvWriter& add(std::string_view text);
    /// Appends an integer field.
    CsvWriter& add(long long value);
    /// Appends `text` as it is (the caller guarantees it needs no quoting, e.g. a number).
    CsvWriter& addRaw(std::string_view text);
    /// Ends the current row.
    void endRow();

    /// Everything written so far.
    const std::string& text() const { return m_text; }

private:
    void separate();

    std::string m_text;
    bool m_rowStarted = false;
};

} // namespace motioncuts
