#include "bgonav/world/Errors.h"

#include <utility>

namespace
{
    std::string composeMessage(const std::string &file, const std::string &field, const std::string &message)
    {
        std::string text;
        if (!file.empty())
            text += file + ": ";
        if (!field.empty())
            text += field + ": ";
        text += message;
        // One line, so that a tool can print what() as it is.
        for (char &c : text)
            if (c == '\n' || c == '\r')
                c = ' ';
        return text;
    }
}  // namespace

bgonav::InputError::InputError(std::string file, std::string field, const std::string &message)
  : std::runtime_error(composeMessage(file, field, message))
  , file_(std::move(file))
  , field_(std::move(field))
  , reason_(message)
{
}
