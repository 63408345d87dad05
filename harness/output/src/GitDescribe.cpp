#include "bgonav/harness/GitDescribe.h"

#include <cstdio>

std::string bgonav::gitDescribe(const std::string &dir)
{
    const std::string command = "git -C '" + dir + "' describe --always --dirty --abbrev=7 2>/dev/null";
    FILE *pipe = ::popen(command.c_str(), "r");
    if (!pipe)
        return "";
    char buffer[128] = {0};
    std::string out;
    while (std::fgets(buffer, sizeof buffer, pipe))
        out += buffer;
    ::pclose(pipe);
    while (!out.empty() && (out.back() == '\n' || out.back() == ' '))
        out.pop_back();
    return out;
}
