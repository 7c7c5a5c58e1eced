// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

namespace motioncuts {

/// Reads a whole user file into memory, once, with the checks every reader shares.
/// Internal helper of core/io; the readers' public API is AsfReader, AmcReader, ...
class TextFile {
public:
    /// Files larger than this are refused rather than read (2 GiB).
    static constexpr std::uintmax_t kMaxBytes = std::uintmax_t(2) << 30;

    /// The file's bytes. Throws ParseError (line 0) when `path` is missing, is a directory
    /// or another non-regular file, cannot be read, or is larger than kMaxBytes.
    /// An empty file is returned as an empty string (each parser reports it in its terms).
    static std::string read(const std::string& path);

    /// Throws the ParseError read() gives when `path` is missing or not a regular file
    /// ("is a directory, not a file", "is a named pipe (FIFO), not a regular file", ...).
    static void requireRegularFile(const std::string& path);
};

} // namespace motioncuts
