#include "bgonav/world/Errors.h"

#include <algorithm>
#include <iterator>
#include <utility>
#include <vector>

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

    std::size_t editDistance(const std::string &a, const std::string &b)
    {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j)
            row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i)
        {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j)
            {
                const std::size_t above = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
                diagonal = above;
            }
        }
        return row[b.size()];
    }
}  // namespace

bgonav::InputError::InputError(std::string file, std::string field, const std::string &message)
  : std::runtime_error(composeMessage(file, field, message))
  , file_(std::move(file))
  , field_(std::move(field))
  , reason_(message)
{
}

namespace
{
    template <class Keys>
    std::string guessFor(const std::string &key, const Keys &known)
    {
        std::string closest;
        std::size_t closestEdits = 3;  // a likely typo is at most two edits away
        for (const auto &k : known)
        {
            const std::size_t edits = editDistance(key, k);
            if (edits < closestEdits)
            {
                closestEdits = edits;
                closest = k;
            }
        }
        return closest.empty() ? "" : " (did you mean '" + closest + "'?)";
    }

    template <class Keys>
    [[noreturn]] void throwUnknownKey(const std::string &file, const std::string &field, const std::string &key,
                                      const Keys &known)
    {
        const std::vector<std::string> names(std::begin(known), std::end(known));
        throw bgonav::InputError(file, field,
                                 "unknown key" + guessFor(key, known) + "; expected one of: " + bgonav::joinNames(names));
    }
}  // namespace

void bgonav::requireKnownKey(const std::string &file, const std::string &field, const std::string &key,
                             std::initializer_list<const char *> known)
{
    for (const char *k : known)
        if (key == k)
            return;
    throwUnknownKey(file, field, key, known);
}

void bgonav::requireKnownKey(const std::string &file, const std::string &field, const std::string &key,
                             const std::vector<std::string> &known)
{
    for (const std::string &k : known)
        if (key == k)
            return;
    throwUnknownKey(file, field, key, known);
}

std::string bgonav::didYouMean(const std::string &key, const std::vector<std::string> &known)
{
    return guessFor(key, known);
}

std::string bgonav::joinNames(const std::vector<std::string> &names)
{
    std::string out;
    for (const auto &name : names)
        out += (out.empty() ? "" : ", ") + name;
    return out;
}
