#pragma once

#include <string>
#include <vector>

namespace bgonav
{
    /** \brief The one way every command writes an output file (--json, --svg, bench --log, reproduce --out):
        the text goes to a temporary file beside `file` and is renamed onto it only once it is complete, so that a
        failed or interrupted write leaves an existing file byte-identical and a reader never sees half a file.
        Throws InputError(file, field, ...) when the folder cannot take the file. */
    void writeOutputFile(const std::string &file, const std::string &text, const std::string &field);

    /** \brief Checks before any work that `file` can be written by writeOutputFile: not a directory, its folder
        exists and is writable. Creates nothing. Throws InputError(file, field, ...). */
    void requireWritableOutput(const std::string &file, const std::string &field);

    /** \brief Throws InputError(output, field, "is one of the inputs ...") when `output` names the same file as one
        of `inputs` (same device and inode, so also through another path or a link), before any work: writing it
        would destroy the input. Outputs that do not exist yet cannot be inputs. */
    void refuseOutputOntoInputs(const std::string &output, const std::string &field,
                                const std::vector<std::string> &inputs);

    /** \brief A command's output file and the option that named it ("" file: not asked for). */
    struct OutputOption
    {
        std::string file;
        std::string option;
    };

    /** \brief The check every command makes before any work: each output asked for is writable
        (requireWritableOutput), is none of the inputs (refuseOutputOntoInputs) and no other output names the same
        file. */
    void checkOutputs(const std::vector<std::string> &inputs, const std::vector<OutputOption> &outputs);
}  // namespace bgonav
