// SPDX-License-Identifier: MIT
#include "core/io/text_file.h"

#include "core/io/parse_error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

#include <sys/mman.h>

namespace motioncuts {

void TextFile::requireRegularFile(const std::string& path)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status))
        throw ParseError(path, 0, 0, "cannot open file: no such file");
    switch (status.type()) {
    case fs::file_type::regular:
        return;
    case fs::file_type::directory:
        throw ParseError(path, 0, 0, "is a directory, not a file");
    case fs::file_type::fifo:
        throw ParseError(path, 0, 0, "is a named pipe (FIFO), not a regular file");
    case fs::file_type::socket:
        throw ParseError(path, 0, 0, "is a socket, not a regular file");
    case fs::file_type::character:
    case fs::file_type::block:
        throw ParseError(path, 0, 0, "is a device, not a regular file");
    default:
        throw ParseError(path, 0, 0, "is not a regular file");
    }
}

void TextFile::Unmap::operator()(char* bytes) const
{
    ::munmap(bytes, length);
}

TextFile::TextFile(std::unique_ptr<char, Unmap> bytes, std::size_t size)
    : m_bytes(std::move(bytes))
    , m_size(size)
{
}

TextFile TextFile::read(const std::string& path)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    // Only regular files: a FIFO or device could block forever or never end.
    requireRegularFile(path);
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec)
        throw ParseError(path, 0, 0, "cannot read file size: " + ec.message());
    if (size > kMaxBytes)
        throw ParseError(path, 0, 0,
                         "file is " + std::to_string(size) + " bytes, larger than the 2 GiB limit; refusing to read it");

    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file)
        throw ParseError(path, 0, 0, std::string("cannot open file: ") + std::strerror(errno));
    if (size == 0)
        return TextFile(std::unique_ptr<char, Unmap>(nullptr, Unmap{}), 0);
    // From 2 MB on, a whole number of 2 MB pages, which the kernel places on a 2 MB boundary
    // and the hint backs with huge pages (as the heap's were): a fault per 2 MB, not per 4 KB.
    // A smaller file would pay for zeroing a 2 MB page it mostly does not use.
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    const bool huge = size >= kHuge;
    const std::size_t length = huge ? (std::size_t(size) + kHuge - 1) / kHuge * kHuge : std::size_t(size);
    void* mapped = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED)
        throw ParseError(path, 0, 0,
                         "cannot hold the file's " + std::to_string(size) + " bytes in memory: " + std::strerror(errno));
#ifdef MADV_HUGEPAGE
    if (huge)
        (void)::madvise(mapped, length, MADV_HUGEPAGE);
#endif
    std::unique_ptr<char, Unmap> bytes(static_cast<char*>(mapped), Unmap{length});
    const size_t got = std::fread(bytes.get(), 1, std::size_t(size), file.get());
    if (got != size)
        throw ParseError(path, 0, 0,
                         "read " + std::to_string(got) + " of " + std::to_string(size) + " bytes (file changed or unreadable)");
    return TextFile(std::move(bytes), std::size_t(size));
}

} // namespace motioncuts
