#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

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

    /** \brief Returns when key is one of `known`; otherwise throws InputError(file, field, "unknown key (did you
        mean 'K'?); expected one of: ..."), naming the closest known key when it is at most two edits away. Every
        reader of a configuration file calls it, so that a misspelt key never falls back to a default silently. */
    void requireKnownKey(const std::string &file, const std::string &field, const std::string &key,
                         std::initializer_list<const char *> known);
    /** \brief As above, for a set of keys known only at run time (e.g. a module's parameter names). */
    void requireKnownKey(const std::string &file, const std::string &field, const std::string &key,
                         const std::vector<std::string> &known);
    /** \brief " (did you mean 'K'?)" for the known key K closest to `key` when it is at most two edits away,
        else "": for messages that list the known keys in their own words. */
    std::string didYouMean(const std::string &key, const std::vector<std::string> &known);
    /** \brief "a, b, c": the names as an error message lists the known choices. */
    std::string joinNames(const std::vector<std::string> &names);
}  // namespace bgonav
