// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace motioncuts {

/// A user file's bytes, read whole, once, with the checks every reader shares.
/// Internal helper of core/io; the readers' public API is AsfReader, AmcReader, ...
///
/// The bytes live in a mapping of their own, returned to the system when the TextFile goes:
/// a clip's text is read, parsed and dropped, and in the heap it would leave a hole below the
/// motion decoded from it that later blocks cannot grow into. A one-shot `segment` keeps its
/// heap for huge pages and never trims it, so an hour of capture (331 MB of AMC) kept those
/// pages resident beside its 0.6 GB graph.
class TextFile {
public:
    /// Files larger than this are refused rather than read (2 GiB).
    static constexpr std::uintmax_t kMaxBytes = std::uintmax_t(2) << 30;

    /// The file's bytes. Throws ParseError (line 0) when `path` is missing, is a directory
    /// or another non-regular file, cannot be read, or is larger than kMaxBytes.
    /// An empty file gives empty text (each parser reports it in its terms).
    static TextFile read(const std::string& path);

    /// Throws the ParseError read() gives when `path` is missing or not a regular file
    /// ("is a directory, not a file", "is a named pipe (FIFO), not a regular file", ...).
    static void requireRegularFile(const std::string& path);

    std::string_view text() const { return {m_bytes.get(), m_size}; }
    operator std::string_view() const { return text(); }

private:
    struct Unmap {
        std::size_t length = 0;
        void operator()(char* bytes) const;
    };
    TextFile(std::unique_ptr<char, Unmap> bytes, std::size_t size);

    std::unique_ptr<char, Unmap> m_bytes;
    std::size_t m_size = 0;
};

} // namespace motioncuts
