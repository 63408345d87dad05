#pragma once

#include <string>

namespace bgonav
{
    /** \brief Writes a whole text output file (HTML replay pages, SVG plots). Every new output of the replay and
        plot writers goes through this one function, so that how outputs are written (e.g. atomically) is decided
        in one place. Throws InputError naming the file and `what` (e.g. "HTML page") when it cannot be written. */
    void writeTextOutput(const std::string &file, const std::string &text, const std::string &what);
}  // namespace bgonav
