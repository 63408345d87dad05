#pragma once

// The generator and oracle tests' own geometry, sharing no code with the library: distances by closed form or
// by dense sampling, and a grid flood fill for "is there a way from A to B".

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace independent
{
    struct Rect
    {
        Eigen::Vector2d lo, hi;
    };

    inline double pointRect(const Eigen::Vector2d &p, const Rect &r)
    {
        const double dx = std::max({r.lo.x() - p.x(), 0.0, p.x() - r.hi.x()});
        const double dy = std::max({r.lo.y() - p.y(), 0.0, p.y() - r.hi.y()});
        return std::hypot(dx, dy);
    }

    /** Distance from p to the box of half extents h swept along from -> to, by sampling the segment every
        millimetre at most: at most 0.5 mm too large. */
    inline double sweptBoxDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &from, const Eigen::Vector2d &to,
                                   const Eigen::Vector2d &h)
    {
        const int n = std::max(1, int(std::ceil((to - from).norm() / 0.001)));
        double best = 1e18;
        for (int i = 0; i <= n; ++i)
        {
            const Eigen::Vector2d c = from + (to - from) * (double(i) / n);
            best = std::min(best, pointRect(p, {c - h, c + h}));
        }
        return best;
    }

    /** Flood fill over the cells of `cell` metres inside [lo, hi] whose centres satisfy `free`, 8-connected;
        true when the cell of `b` is reached from the cell of `a`. */
    inline bool connected(const Eigen::Vector2d &lo, const Eigen::Vector2d &hi, double cell, const Eigen::Vector2d &a,
                          const Eigen::Vector2d &b, const std::function<bool(const Eigen::Vector2d &)> &free)
    {
        const int nx = int((hi.x() - lo.x()) / cell), ny = int((hi.y() - lo.y()) / cell);
        const auto index = [&](const Eigen::Vector2d &p) {
            const int i = std::clamp(int((p.x() - lo.x()) / cell), 0, nx - 1);
            const int j = std::clamp(int((p.y() - lo.y()) / cell), 0, ny - 1);
            return std::make_pair(i, j);
        };
        const auto centre = [&](int i, int j) { return Eigen::Vector2d(lo.x() + (i + 0.5) * cell, lo.y() + (j + 0.5) * cell); };
        std::vector<char> seen(std::size_t(nx) * ny, 0);
        const auto [ai, aj] = index(a);
        const auto [bi, bj] = index(b);
        std::deque<std::pair<int, int>> open{{ai, aj}};
        seen[std::size_t(aj) * nx + ai] = 1;
        while (!open.empty())
        {
            const auto [i, j] = open.front();
            open.pop_front();
            if (i == bi && j == bj)
                return true;
            for (int di = -1; di <= 1; ++di)
                for (int dj = -1; dj <= 1; ++dj)
                {
                    const int u = i + di, v = j + dj;
                    if (u < 0 || v < 0 || u >= nx || v >= ny || seen[std::size_t(v) * nx + u] || !free(centre(u, v)))
                        continue;
                    seen[std::size_t(v) * nx + u] = 1;
                    open.emplace_back(u, v);
                }
        }
        return false;
    }
}  // namespace independent
