// Reference shortest paths (visibility graph over octagon-grown boxes) against closed-form answers.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "bgonav/world/VisibilityGraph.h"

using namespace bgonav;
using bgonav::test::box2;

namespace
{
    Eigen::Vector3d p2(double x, double y) { return {x, y, 0.0}; }

    /** \brief True optimum for a disc of radius r from S over a wall [4, 6] x [0, 8] to the mirror
        point of S: tangent to the corner circle at (4, 8), arc to its top, along the top, and back. */
    double roundCornerOptimum(const Eigen::Vector2d &s, double r)
    {
        const Eigen::Vector2d c(4.0, 8.0);
        const double d = (s - c).norm();
        const double tangent = std::sqrt(d * d - r * r);
        const double alpha = std::atan2(s.y() - c.y(), s.x() - c.x());
        double theta = alpha - std::acos(r / d);  // angle of the tangent point on the corner circle
        while (theta < 0.0)
            theta += 2.0 * M_PI;
        return 2.0 * (tangent + r * (theta - M_PI / 2.0)) + 2.0;
    }
}  // namespace

TEST(ReferencePath, EmptyWorldIsTheStraightLine)
{
    const World w(2, box2(0, 0, 10, 10), {});
    EXPECT_NEAR(shortestPathLength2D(w, p2(1, 1), p2(9, 7), 0.5), 10.0, 1e-12);
    const ReferencePath path = shortestReferencePath2D(w, p2(1, 1), p2(9, 7), 0.5);
    ASSERT_EQ(path.points.size(), 2u);
}

TEST(ReferencePath, WallMatchesClosedFormAndBracketsTheRoundCornerOptimum)
{
    const double r = 0.5;
    const World w(2, box2(0, 0, 10, 10), {box2(4, 0, 6, 8)});
    const Eigen::Vector3d s = p2(1, 1), g = p2(9, 1);
    // Circumscribed octagon: sides at distance r, corner cut through (3.5, 8 + t) and (4 - t, 8.5).
    const double t = r * std::tan(M_PI / 8.0);
    const Eigen::Vector2d v1(4 - r, 8 + t), v2(4 - t, 8 + r);
    const double expectedUpper = 2.0 * ((v1 - s.head<2>()).norm() + (v2 - v1).norm()) + (2.0 + 2.0 * t);
    const ReferencePath upper = shortestReferencePath2D(w, s, g, r);
    EXPECT_NEAR(upper.length, expectedUpper, 1e-9);
    ASSERT_EQ(upper.points.size(), 6u);
    EXPECT_NEAR((upper.points[1] - v1).norm(), 0.0, 1e-12);

    const double exact = roundCornerOptimum(s.head<2>(), r);
    const double lower = shortestPathLowerBound2D(w, s, g, r);
    EXPECT_LT(lower, exact);
    EXPECT_LT(exact, upper.length);
    EXPECT_LT(upper.length - exact, 2 * 0.09 * r);  // two 90-degree-ish turns
    // The reference path is flown safely by the disc: clearance >= r along every segment.
    for (std::size_t i = 0; i + 1 < upper.points.size(); ++i)
    {
        const Eigen::Vector3d a(upper.points[i].x(), upper.points[i].y(), 0), b(upper.points[i + 1].x(), upper.points[i + 1].y(), 0);
        EXPECT_TRUE(w.isSegmentFree(a, b, r * (1 - 1e-9))) << i;
    }
}

TEST(ReferencePath, StaysInsideTheBoundsAndReportsNoPath)
{
    const double r = 0.5;
    // The wall touches the bottom bound; going below it is not allowed.
    const World w(2, box2(0, 0, 10, 10), {box2(4, 0, 6, 8)});
    const ReferencePath path = shortestReferencePath2D(w, p2(1, 1), p2(9, 1), r);
    ASSERT_GE(path.points.size(), 3u);
    for (std::size_t i = 1; i + 1 < path.points.size(); ++i)
        EXPECT_GT(path.points[i].y(), 8.0) << "bend " << i << " does not go over the wall";
    // A wall across the whole map: no path.
    const World closed(2, box2(0, 0, 10, 10), {box2(4, 0, 6, 9.6)});
    EXPECT_TRUE(std::isinf(shortestPathLength2D(closed, p2(1, 1), p2(9, 1), r)));
    EXPECT_TRUE(shortestReferencePath2D(closed, p2(1, 1), p2(9, 1), r).points.empty());
    // Start inside a grown obstacle: no path.
    EXPECT_TRUE(std::isinf(shortestPathLength2D(w, p2(3.7, 5), p2(9, 1), r)));
    EXPECT_THROW(shortestPathLength2D(w, p2(1, 1), p2(9, 1), 0.0), std::invalid_argument);
}

TEST(ReferencePath, RandomWorldsGiveFeasibleBracketingPaths)
{
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(5.0, 95.0), size(2.0, 12.0);
    for (int world = 0; world < 3; ++world)
    {
        std::vector<Box> boxes;
        for (int i = 0; i < 40; ++i)
        {
            const double x = u(rng), y = u(rng);
            boxes.push_back(box2(x, y, x + size(rng), y + size(rng)));
        }
        const World w(2, box2(0, 0, 100, 100), boxes);
        const double r = 1.0;
        int found = 0;
        for (int q = 0; q < 5; ++q)
        {
            const Eigen::Vector3d s = p2(u(rng), u(rng)), g = p2(u(rng), u(rng));
            if (!w.isFree(s, 1.2 * r) || !w.isFree(g, 1.2 * r))
                continue;
            const ReferencePath upper = shortestReferencePath2D(w, s, g, r);
            const double lower = shortestPathLowerBound2D(w, s, g, r);
            if (std::isinf(upper.length))
                continue;
            ++found;
            EXPECT_LE(lower, upper.length + 1e-9);
            EXPECT_GE(lower, (g - s).norm() - 1e-9);
            double sum = 0.0;
            for (std::size_t i = 0; i + 1 < upper.points.size(); ++i)
            {
                const Eigen::Vector3d a(upper.points[i].x(), upper.points[i].y(), 0),
                    b(upper.points[i + 1].x(), upper.points[i + 1].y(), 0);
                sum += (b - a).norm();
                EXPECT_GT(test::segmentBoxesDistance(a, b, boxes, 2), r - 1e-7) << world << " " << q << " " << i;
            }
            EXPECT_NEAR(sum, upper.length, 1e-9);
        }
        EXPECT_GT(found, 0);
    }
}
