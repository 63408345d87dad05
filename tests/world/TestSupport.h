#pragma once

// Helpers for the world tests: temporary files and an analytic geometry reference that shares no
// code with the library (no FCL).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <unistd.h>

#include "bgonav/world/Errors.h"
#include "bgonav/world/Geometry.h"

namespace bgonav::test
{
    /** \brief Path of `relative` inside the repository's data/ folder (the public benchmark maps). */
    inline std::string dataFile(const std::string &relative)
    {
        return std::string(BGONAV_DATA_DIR) + "/" + relative;
    }

    /** \brief A fresh folder under /tmp, removed with its files at the end of the test. */
    class TempDir
    {
    public:
        TempDir()
        {
            std::string pattern = "/tmp/bgonav_world_test_XXXXXX";
            char *made = mkdtemp(pattern.data());
            if (made == nullptr)
                throw std::runtime_error("mkdtemp failed");
            path_ = made;
        }
        ~TempDir()
        {
            for (const std::string &f : files_)
                std::remove(f.c_str());
            rmdir(path_.c_str());
        }
        const std::string &path() const { return path_; }

        std::string write(const std::string &name, const std::string &contents)
        {
            const std::string file = path_ + "/" + name;
            std::ofstream out(file, std::ios::binary);
            out << contents;
            files_.push_back(file);
            return file;
        }

    private:
        std::string path_;
        std::vector<std::string> files_;
    };

    /** \brief Euclidean distance from p to the closed box b in the first `dim` coordinates. */
    inline double pointBoxDistance(const Eigen::Vector3d &p, const Box &b, int dim)
    {
        double s = 0.0;
        for (int i = 0; i < dim; ++i)
        {
            const double d = std::max({0.0, b.min[i] - p[i], p[i] - b.max[i]});
            s += d * d;
        }
        return std::sqrt(s);
    }

    /** \brief Distance from segment a-b to box b: the point-box distance is convex along the segment,
        so a ternary search finds its minimum (to ~1e-13 of the segment length after 200 steps). */
    inline double segmentBoxDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &c, const Box &b, int dim)
    {
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 200; ++it)
        {
            const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
            if (pointBoxDistance(a + m1 * (c - a), b, dim) < pointBoxDistance(a + m2 * (c - a), b, dim))
                hi = m2;
            else
                lo = m1;
        }
        return std::min({pointBoxDistance(a + 0.5 * (lo + hi) * (c - a), b, dim), pointBoxDistance(a, b, dim),
                         pointBoxDistance(c, b, dim)});
    }

    inline double segmentBoxesDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &c,
                                       const std::vector<Box> &boxes, int dim)
    {
        double d = INFINITY;
        for (const Box &b : boxes)
            d = std::min(d, segmentBoxDistance(a, c, b, dim));
        return d;
    }

    inline double pointBoxesDistance(const Eigen::Vector3d &p, const std::vector<Box> &boxes, int dim)
    {
        double d = INFINITY;
        for (const Box &b : boxes)
            d = std::min(d, pointBoxDistance(p, b, dim));
        return d;
    }

    inline Box box2(double x0, double y0, double x1, double y1)
    {
        Box b;
        b.min = Eigen::Vector3d(x0, y0, 0.0);
        b.max = Eigen::Vector3d(x1, y1, 0.0);
        return b;
    }

    inline Box box3(double x0, double y0, double z0, double x1, double y1, double z1)
    {
        Box b;
        b.min = Eigen::Vector3d(x0, y0, z0);
        b.max = Eigen::Vector3d(x1, y1, z1);
        return b;
    }
}  // namespace bgonav::test

/** \brief Runs `statement`, which must throw bgonav::InputError naming `file` and `field`; the message
    must contain `fragment`. */
#define EXPECT_INPUT_ERROR(statement, expectedFile, expectedField, fragment)                                  \
    do                                                                                                          \
    {                                                                                                           \
        try                                                                                                     \
        {                                                                                                       \
            statement;                                                                                          \
            ADD_FAILURE() << "no InputError from " #statement;                                                 \
        }                                                                                                       \
        catch (const bgonav::InputError &e)                                                                     \
        {                                                                                                       \
            EXPECT_EQ(e.file(), std::string(expectedFile)) << e.what();                                        \
            EXPECT_EQ(e.field(), std::string(expectedField)) << e.what();                                      \
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)                                 \
                << "message '" << e.what() << "' lacks '" << fragment << "'";                                  \
            if (!std::string(expectedFile).empty())                                                             \
            {                                                                                                   \
                EXPECT_NE(std::string(e.what()).find(expectedFile), std::string::npos) << e.what();            \
            }                                                                                                   \
        }                                                                                                       \
    } while (false)
