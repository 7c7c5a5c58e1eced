// SPDX-License-Identifier: MIT
#include "core/io/text_file.h"

#include "core/io/parse_error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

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

std::string TextFile::read(const std::string& path)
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
    std::string bytes;
    bytes.resize(size_t(size));
    const size_t got = size ? std::fread(bytes.data(), 1, bytes.size(), file.get()) : 0;
    if (got != bytes.size())
        throw ParseError(path, 0, 0,
                         "read " + std::to_string(got) + " of " + std::to_string(size) + " bytes (file changed or unreadable)");
    return bytes;
}

} // namespace motioncuts
