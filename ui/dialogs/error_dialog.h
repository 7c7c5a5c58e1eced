// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

namespace motioncuts {

class ParseError;

/// Turns core errors into text a person can act on.
class ErrorDialog {
public:
    /// "86_01.amc, line 12, column 3: expected 6 values for root" (line/column left out when 0).
    static QString describe(const ParseError& error);
    /// The full path and position, for a dialog's details area.
    static QString details(const ParseError& error);
};

} // namespace motioncuts
