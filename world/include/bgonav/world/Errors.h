#pragma once

#include <stdexcept>
#include <string>

namespace bgonav
{
    /** \brief Bad user input: a malformed or missing file, a field out of range, an impossible problem.
        what() reads "FILE: FIELD: MESSAGE" (FILE or FIELD left out when empty), one line, so a tool can
        print it as it is and exit non-zero. */
    class InputError : public std::runtime_error
    {
    public:
        InputError(std::string file, std::string field, const std::string &message);

        const std::string &file() const { return file_; }
        const std::string &field() const { return field_; }
        /** \brief The message without the file and field prefix. */
        const std::string &reason() const { return reason_; }

    private:
        std::string file_;
        std::string field_;
        std::string reason_;
    };
}  // namespace bgonav
