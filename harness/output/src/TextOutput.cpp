#include "bgonav/harness/TextOutput.h"

#include <fstream>

#include "bgonav/world/Errors.h"

void bgonav::writeTextOutput(const std::string &file, const std::string &text, const std::string &what)
{
    std::ofstream out(file, std::ios::binary);
    if (!out)
        throw InputError(file, "", "cannot open the " + what + " for writing");
    out << text;
    out.close();
    if (!out)
        throw InputError(file, "", "writing the " + what + " failed");
}
