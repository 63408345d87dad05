#include "bgonav/harness/SweptCollision.h"

#include <algorithm>
#include <cmath>

namespace bgonav::harness
{
    namespace
    {
        constexpr int kMaxDepth = 40;  // bisection depth; the bound shrinks by 4 per level

        double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() * b.y() - a.y() * b.x(); }

        bool segmentsIntersect(const Eigen::Vector2d &p1, const Eigen::Vector2d &p2, const Eigen::Vector2d &q1,
                               const Eigen::Vector2d &q2)
        {
            const double d1 = cross(q2 - q1, p1 - q1), d2 = cross(q2 - q1, p2 - q1);
            const double d3 = cross(p2 - p1, q1 - p1), d4 = cross(p2 - p1, q2 - p1);
            if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
                return true;
            return false;  // touching cases are covered by the vertex distances being 0
        }

        Eigen::Vector3d to3(const Eigen::Vector2d &p) { return {p.x(), p.y(), 0.0}; }
    }  // namespace

    double pointRectangleDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &lo, const Eigen::Vector2d &hi)
    {
        const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
        const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
        return std::hypot(dx, dy);
    }

    double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const Eigen::Vector2d ab = b - a;
        const double len2 = ab.squaredNorm();
        double s = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
        s = std::clamp(s, 0.0, 1.0);
        return (p - (a + s * ab)).norm();
    }

    double segmentRectangleDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &lo,
                                    const Eigen::Vector2d &hi)
    {
        const Eigen::Vector2d corners[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
        double d = std::min(pointRectangleDistance(a, lo, hi), pointRectangleDistance(b, lo, hi));
        if (d == 0.0)
            return 0.0;
        for (int i = 0; i < 4; ++i)
            if (segmentsIntersect(a, b, corners[i], corners[(i + 1) % 4]))
                return 0.0;
        for (const auto &c : corners)
            d = std::min(d, pointSegmentDistance(c, a, b));
        return d;
    }

    Pose2 integrateUnicycle(const Pose2 &start, double v, double w, double t)
    {
        Pose2 out;
        out.heading = start.heading + w * t;
        if (std::abs(w) < 1e-12)
        {
            out.x = start.x + v * t * std::cos(start.heading);
            out.y = start.y + v * t * std::sin(start.heading);
        }
        else
        {
            const double r = v / w;
            out.x = start.x + r * (std::sin(out.heading) - std::sin(start.heading));
            out.y = start.y - r * (std::cos(out.heading) - std::cos(start.heading));
        }
        return out;
    }

    double arcChordDeviation(double v, double w, double dt) { return std::abs(v * w) * dt * dt / 8.0; }

    bool SweptCollision::hitsStatic(const World &world, const Pose2 &start, double v, double w, double dt,
                                    double radius) const
    {
        struct Piece
        {
            double t0, t1;
            int depth;
        };
        std::vector<Piece> stack{{0.0, dt, 0}};
        while (!stack.empty())
        {
            const Piece piece = stack.back();
            stack.pop_back();
            const Eigen::Vector2d a = integrateUnicycle(start, v, w, piece.t0).position();
            const Eigen::Vector2d b = integrateUnicycle(start, v, w, piece.t1).position();
            if (!world.isFree(to3(a), radius) || !world.isFree(to3(b), radius))
                return true;  // a real position of the flight touches
            const double bound = arcChordDeviation(v, w, piece.t1 - piece.t0);
            if (world.isSegmentFree(to3(a), to3(b), radius + bound))
                continue;
            if (bound == 0.0 || bound < tolerance || piece.depth >= kMaxDepth)
                return true;
            const double mid = 0.5 * (piece.t0 + piece.t1);
            stack.push_back({piece.t0, mid, piece.depth + 1});
            stack.push_back({mid, piece.t1, piece.depth + 1});
        }
        return false;
    }

    bool SweptCollision::hitsMoving(const MovingObstacle &obstacle, double t0, const Pose2 &start, double v, double w,
                                    double dt, double radius) const
    {
        const Eigen::Vector2d half = obstacle.halfExtents();
        auto relative = [&](double t) {  // UAV chord point minus box centre, at time t since step start
            return Eigen::Vector2d(integrateUnicycle(start, v, w, t).position() - obstacle.centre(t0 + t));
        };
        struct Piece
        {
            double t0, t1;
            int depth;
        };
        std::vector<Piece> stack;
        // Split at the box's turning points so that its motion is linear in each piece. The box position at a
        // turning point is continuous, so evaluating it there is exact from both sides.
        double last = 0.0;
        for (double tk : obstacle.turningPoints(t0, t0 + dt))
        {
            stack.push_back({last, tk - t0, 0});
            last = tk - t0;
        }
        stack.push_back({last, dt, 0});
        while (!stack.empty())
        {
            const Piece piece = stack.back();
            stack.pop_back();
            const Eigen::Vector2d a = relative(piece.t0), b = relative(piece.t1);
            if (pointRectangleDistance(a, -half, half) <= radius || pointRectangleDistance(b, -half, half) <= radius)
                return true;
            const double bound = arcChordDeviation(v, w, piece.t1 - piece.t0);
            if (segmentRectangleDistance(a, b, -half, half) > radius + bound)
                continue;
            if (bound == 0.0 || bound < tolerance || piece.depth >= kMaxDepth)
                return true;
            const double mid = 0.5 * (piece.t0 + piece.t1);
            stack.push_back({piece.t0, mid, piece.depth + 1});
            stack.push_back({mid, piece.t1, piece.depth + 1});
        }
        return false;
    }
}  // namespace bgonav::harness
