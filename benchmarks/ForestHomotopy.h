#pragma once

// What part of a path's excess over the shortest path is its homotopy class and what part is local slack, for
// the 2D box worlds of forest_first_path_benchmark.
//
// Class: each box gets a ray from its centre straight up (+y) to the top of the world. Walking the path, every
// crossing of a ray is a letter (box index, +1 left to right, -1 right to left); adjacent letters of the same box
// with opposite signs cancel. Two paths with the same start and goal that are homotopic among the boxes give the
// same reduced word (homotopy in the free space implies homotopy in the plane minus the box centres, where the
// reduced word is the invariant), so different words are different classes.
//
// Local slack: convergedLocalOptimum() pulls a path taut by rounds of subdivision and corner tightening until a
// round no longer shortens it; it only moves vertices along their own legs, so the result stays in the class
// unless a cut sweeps over a whole box (its word says).

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <ompl/geometric/PathGeometric.h>

#include "bgonav/ompl_plugins/PathPostProcessing.h"
#include "bgonav/world/World.h"

namespace bgonav::benchmark
{
    using HomotopyWord = std::vector<std::pair<int, int>>;  // (box index, crossing direction)

    /** \brief The reduced ray-crossing word of the polyline `points` among the boxes of `world`. */
    inline HomotopyWord homotopyWord(const World &world, const std::vector<Eigen::Vector2d> &points)
    {
        HomotopyWord word;
        const auto &boxes = world.obstacles();
        std::vector<std::pair<double, std::pair<int, int>>> crossings;
        for (std::size_t i = 1; i < points.size(); ++i)
        {
            const Eigen::Vector2d &a = points[i - 1], &b = points[i];
            crossings.clear();
            for (std::size_t k = 0; k < boxes.size(); ++k)
            {
                const double cx = 0.5 * (boxes[k].min.x() + boxes[k].max.x());
                const double cy = 0.5 * (boxes[k].min.y() + boxes[k].max.y());
                // Half-open on both sides, so a vertex exactly on a ray is counted once.
                const bool rightward = a.x() < cx && b.x() >= cx, leftward = a.x() >= cx && b.x() < cx;
                if (!rightward && !leftward)
                    continue;
                const double t = (cx - a.x()) / (b.x() - a.x());
                if (a.y() + t * (b.y() - a.y()) <= cy)
                    continue;
                crossings.push_back({t, {static_cast<int>(k), rightward ? 1 : -1}});
            }
            std::sort(crossings.begin(), crossings.end());
            for (const auto &c : crossings)
            {
                if (!word.empty() && word.back().first == c.second.first && word.back().second == -c.second.second)
                    word.pop_back();
                else
                    word.push_back(c.second);
            }
        }
        return word;
    }

    inline std::vector<Eigen::Vector2d> pathPoints(const ompl::geometric::PathGeometric &path)
    {
        std::vector<Eigen::Vector2d> points;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double *v = path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            points.emplace_back(v[0], v[1]);
        }
        return points;
    }

    /** \brief Rounds of (halve every segment, tightenCorners with many passes) until a round gains less than
        1e-6 of the length or 60 rounds ran: a path as short as corner cutting can make it in its class. */
    inline void convergedLocalOptimum(ompl::geometric::PathGeometric &path)
    {
        for (int round = 0; round < 60; ++round)
        {
            const double before = path.length();
            path.subdivide();
            bgonav::tightenCorners(path, {}, 64);
            if (before - path.length() < 1e-6 * before)
                break;
        }
    }
}  // namespace bgonav::benchmark
