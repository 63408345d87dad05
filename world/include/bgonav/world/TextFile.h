#pragma once

// Private helpers of the map and scenario loaders (not installed).

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/stat.h>

#include "bgonav/world/Errors.h"
#include "bgonav/world/Geometry.h"
#include "bgonav/world/InputLimits.h"

namespace bgonav::detail
{
    /** \brief Throws InputError(file, "", ...) unless file names a regular file of at most maxBytes: a device
        (/dev/zero), a FIFO or a directory would be read for ever or not at all. */
    inline void requireRegularFile(const std::string &file, double maxBytes)
    {
        struct stat info
        {
        };
        if (::stat(file.c_str(), &info) != 0)
            throw InputError(file, "", "cannot open file");
        if (S_ISDIR(info.st_mode))
            throw InputError(file, "", "is a directory, expected a file");
        if (!S_ISREG(info.st_mode))
            throw InputError(file, "", "is not a regular file (a device, FIFO or socket cannot be read as a map)");
        requireWithinLimit(file, "", "file size in bytes", double(info.st_size), maxBytes, "max_file_bytes");
    }

    /** \brief Whole file as bytes, after requireRegularFile; InputError(file, "", ...) when it cannot be read.
        The read stops at maxBytes too, for a file that grows while it is read. */
    inline std::string readWholeFile(const std::string &file, double maxBytes = InputLimits().maxFileBytes)
    {
        requireRegularFile(file, maxBytes);
        std::ifstream in(file, std::ios::binary);
        if (!in)
            throw InputError(file, "", "cannot open file");
        std::string contents;
        char buffer[1 << 16];
        while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
        {
            contents.append(buffer, std::size_t(in.gcount()));
            requireWithinLimit(file, "", "file size in bytes", double(contents.size()), maxBytes, "max_file_bytes");
        }
        if (in.bad())
            throw InputError(file, "", "read error");
        return contents;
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

    /** \brief A cell size (or resolution) in [kMinLength, kMaxCoordinate] metres: smaller ones make OMPL's
        segment lengths underflow to 0, larger ones the map's extent overflow. */
    inline void requireCellSize(const std::string &file, const std::string &field, double cellSize)
    {
        if (!std::isfinite(cellSize) || !(cellSize >= kMinLength) || cellSize > kMaxCoordinate)
            throw InputError(file, field, "must be a positive number of metres in [" + formatNumber(kMinLength) + ", " +
                                              formatNumber(kMaxCoordinate) + "], got " + formatNumber(cellSize));
    }

    /** \brief A map's extent (cells times cell size) of at most kMaxCoordinate metres, blamed on `field`. */
    inline void requireExtent(const std::string &file, const std::string &field, const std::string &what,
                              double metres)
    {
        if (!(metres <= kMaxCoordinate))
            throw InputError(file, field, what + " = " + formatNumber(metres) + " m, more than " +
                                              formatNumber(kMaxCoordinate) + " m");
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
