#pragma once

// Private helpers of the map and scenario loaders (not installed).

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "bgonav/world/Errors.h"
#include "bgonav/world/Geometry.h"

namespace bgonav::detail
{
    /** \brief Whole file as bytes; InputError(file, "", ...) when it cannot be read. */
    inline std::string readWholeFile(const std::string &file)
    {
        std::ifstream in(file, std::ios::binary);
        if (!in)
            throw InputError(file, "", "cannot open file");
        std::ostringstream contents;
        contents << in.rdbuf();
        if (in.bad())
            throw InputError(file, "", "read error");
        return contents.str();
    }

    /** \brief Folder part of a path, with a trailing '/', or "" for a bare file name. */
    inline std::string folderOf(const std::string &file)
    {
        const auto slash = file.find_last_of('/');
        return slash == std::string::npos ? std::string() : file.substr(0, slash + 1);
    }

    /** \brief path as written in `referringFile`: absolute paths stay, relative ones are taken from the
        folder of the referring file. */
    inline std::string resolveRelative(const std::string &referringFile, const std::string &path)
    {
        if (!path.empty() && path.front() == '/')
            return path;
        return folderOf(referringFile) + path;
    }

    inline std::string formatNumber(double value)
    {
        std::ostringstream s;
        s << value;
        return s.str();
    }

    /** \brief A box as a scenario file writes it, [xmin, ymin, xmax, ymax] (with z in 3D), for messages. */
    inline std::string formatBox(const Box &b, int dimension)
    {
        std::string s = "[" + formatNumber(b.min.x()) + ", " + formatNumber(b.min.y());
        if (dimension == 3)
            s += ", " + formatNumber(b.min.z());
        s += ", " + formatNumber(b.max.x()) + ", " + formatNumber(b.max.y());
        if (dimension == 3)
            s += ", " + formatNumber(b.max.z());
        return s + "]";
    }
}  // namespace bgonav::detail
