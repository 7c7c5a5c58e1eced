// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace motioncuts {

/// How lenient CsvReader is beyond RFC 4180.
struct CsvReadOptions {
    /// Spaces and tabs around an unquoted field are dropped ("1, 100, walk"); a quoted field
    /// keeps every byte between its quotes. Blanks around the quotes are always allowed.
    bool trimUnquoted = true;
    /// Lines holding only blanks are skipped instead of giving a record of one empty field.
    bool skipBlankLines = true;
    /// A line whose first non-blank byte is this is a comment and skipped; '\0' for none.
    char comment = '#';
};

/// Reads CSV text (RFC 4180) record by record, for every CSV the project reads: fields
/// separated by commas, records by LF or CRLF; a quoted field may hold commas, CR/LF (the
/// record then spans several lines) and doubled quotes (`""` reads as `"`). A UTF-8 BOM is
/// skipped; bytes are passed through as they are (no UTF-8 check).
/// Problems (an unterminated quote, text after a closing quote, a NUL byte) throw ParseError
/// with the path, line and column. Fields are views into the text (or into the reader's
/// buffer for fields with doubled quotes), valid until the next call to next(); the text must
/// outlive the reader.
class CsvReader {
public:
    static constexpr size_t kMaxFields = 4096; ///< per record; more means this is not our CSV

    CsvReader(std::string_view text, std::string path, CsvReadOptions options = {});

    /// Moves to the next record. False at the end of the text.
    bool next();

    size_t size() const { return m_fields.size(); }               ///< fields in the current record
    std::string_view field(size_t i) const;                       ///< i < size()
    std::string_view operator[](size_t i) const { return field(i); }
    bool quoted(size_t i) const { return m_fields.at(i).quoted; } ///< the field was in quotes
    int line() const { return m_recordLine; }                     ///< 1-based line where the record starts
    int lineOf(size_t i) const { return m_fields.at(i).line; }    ///< 1-based line of field i
    int columnOf(size_t i) const { return m_fields.at(i).column; } ///< 1-based byte column of field i
    const std::string& path() const { return m_path; }

    /// Throws ParseError at the current record's line.
    [[noreturn]] void fail(const std::string& message) const;
    /// Throws ParseError at field i's line and column.
    [[noreturn]] void failAt(size_t i, const std::string& message) const;

private:
    struct Field {
        size_t offset = 0;
        size_t size = 0;
        bool inBuffer = false; // unescaped copy in m_buffer (the field had doubled quotes)
        bool quoted = false;
        int line = 0;
        int column = 0;
    };

    bool skipIgnoredLine();
    void readRecord();
    size_t readQuoted(size_t quote, Field& field);
    size_t readUnquoted(size_t start, Field& field);
    [[noreturn]] void failAtOffset(size_t offset, const std::string& message) const;
    int columnAt(size_t offset) const { return int(offset - m_lineStart) + 1; }

    std::string_view m_text;
    std::string m_path;
    CsvReadOptions m_options;
    size_t m_pos = 0;
    size_t m_lineStart = 0;
    int m_line = 1;
    int m_recordLine = 0;
    std::vector<Field> m_fields;
    std::string m_buffer;
};

} // namespace motioncuts
