#include "bgonav/harness/OutputFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include "bgonav/world/Errors.h"

namespace
{
    std::string folderOf(const std::string &file)
    {
        const auto slash = file.find_last_of('/');
        if (slash == std::string::npos)
            return ".";
        return slash == 0 ? "/" : file.substr(0, slash);
    }

    /** \brief A name beside `file` that no other process writes: the same folder keeps rename() atomic. */
    std::string temporaryNameFor(const std::string &file)
    {
        const auto slash = file.find_last_of('/');
        const std::string folder = slash == std::string::npos ? "" : file.substr(0, slash + 1);
        const std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
        return folder + "." + name + ".tmp" + std::to_string(::getpid());
    }
}  // namespace

void bgonav::requireWritableOutput(const std::string &file, const std::string &field)
{
    if (file.empty())
        throw InputError("", field, "a file name is required");
    struct stat info
    {
    };
    if (::stat(file.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
        throw InputError(file, field, "is a directory; expected a file name");
    const std::string folder = folderOf(file);
    if (::stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
        throw InputError(file, field, "cannot be written: the folder '" + folder + "' does not exist");
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw InputError(file, field, "cannot be written: no permission to write in '" + folder + "'");
}

void bgonav::writeOutputFile(const std::string &file, const std::string &text, const std::string &field)
{
    requireWritableOutput(file, field);
    const std::string temporary = temporaryNameFor(file);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
            throw InputError(file, field, "cannot open a temporary file beside it for writing");
        out << text;
        out.close();
        if (!out)
        {
            std::remove(temporary.c_str());
            throw InputError(file, field, "writing failed (disk full?); the file was left as it was");
        }
    }
    if (std::rename(temporary.c_str(), file.c_str()) != 0)
    {
        const std::string why = std::strerror(errno);
        std::remove(temporary.c_str());
        throw InputError(file, field, "cannot be replaced: " + why);
    }
}

void bgonav::checkOutputs(const std::vector<std::string> &inputs, const std::vector<OutputOption> &outputs)
{
    for (std::size_t i = 0; i < outputs.size(); ++i)
    {
        const OutputOption &o = outputs[i];
        if (o.file.empty())
            continue;
        requireWritableOutput(o.file, o.option);
        refuseOutputOntoInputs(o.file, o.option, inputs);
        for (std::size_t j = 0; j < i; ++j)
            if (outputs[j].file == o.file)
                throw InputError(o.file, o.option, "is also the " + outputs[j].option + " file: give each output its own name");
    }
}

void bgonav::refuseOutputOntoInputs(const std::string &output, const std::string &field,
                                    const std::vector<std::string> &inputs)
{
    struct stat out
    {
    };
    if (output.empty() || ::stat(output.c_str(), &out) != 0)
        return;
    for (const std::string &input : inputs)
    {
        struct stat in
        {
        };
        if (!input.empty() && ::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            throw InputError(output, field, "is one of the inputs ('" + input +
                                                "'); writing it would destroy it: choose another file name");
    }
}
