// SPDX-License-Identifier: MIT
#pragma once

namespace motioncuts {

/// Options shared by every writer in core/io.
struct WriteOptions {
    /// Replace an existing destination file. When false, writing to an existing path throws
    /// std::runtime_error and leaves that file untouched.
    bool overwrite = false;
};

} // namespace motioncuts
