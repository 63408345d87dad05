#include "bgonav/world/VisibilityGraph.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace bgonav
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        /** \brief A convex polygon, vertices counter-clockwise, with its bounding box. */
        struct ConvexPolygon
        {
            std::vector<Eigen::Vector2d> vertices;
            Eigen::Vector2d lo, hi;
        };

        ConvexPolygon makePolygon(std::vector<Eigen::Vector2d> vertices)
        {
            ConvexPolygon p;
            p.lo = p.hi = vertices.front();
            for (const auto &v : vertices)
            {
                p.lo = p.lo.cwiseMin(v);
                p.hi = p.hi.cwiseMax(v);
            }
            p.vertices = std::move(vertices);
            return p;
        }

        /** \brief Box grown by an axis-aligned octagon: sides pushed out by `apothem`, corners cut at
            45 degrees through (x1 + apothem, y1 + halfEdge) and (x1 + halfEdge, y1 + apothem). */
        ConvexPolygon grownBox(const Box &b, double apothem, double halfEdge)
        {
            const double x0 = b.min.x(), y0 = b.min.y(), x1 = b.max.x(), y1 = b.max.y();
            const double a = apothem, h = halfEdge;
            return makePolygon({{x0 - h, y0 - a},
                                {x1 + h, y0 - a},
                                {x1 + a, y0 - h},
                                {x1 + a, y1 + h},
                                {x1 + h, y1 + a},
                                {x0 - h, y1 + a},
                                {x0 - a, y1 + h},
                                {x0 - a, y0 - h}});
        }

        ConvexPolygon rectangle(double x0, double y0, double x1, double y1)
        {
            return makePolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
        }

        double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() * b.y() - a.y() * b.x(); }

        /** \brief p lies in the open interior of the polygon (more than eps inside every edge). */
        bool strictlyInside(const ConvexPolygon &poly, const Eigen::Vector2d &p, double eps)
        {
            if ((p.array() <= poly.lo.array() + eps).any() || (p.array() >= poly.hi.array() - eps).any())
                return false;
            const std::size_t n = poly.vertices.size();
            for (std::size_t i = 0; i < n; ++i)
            {
                const Eigen::Vector2d &a = poly.vertices[i], &b = poly.vertices[(i + 1) % n];
                const Eigen::Vector2d edge = b - a;
                if (cross(edge, p - a) <= eps * edge.norm())
                    return false;
            }
            return true;
        }

        /** \brief The segment meets the open interior of the convex polygon. Separating axis test over the
            polygon's edge normals and the segment's normal; touching (within eps) does not count. */
        bool crossesInterior(const ConvexPolygon &poly, const Eigen::Vector2d &s0, const Eigen::Vector2d &s1,
                             double eps)
        {
            if (std::max(s0.x(), s1.x()) <= poly.lo.x() + eps || std::min(s0.x(), s1.x()) >= poly.hi.x() - eps ||
                std::max(s0.y(), s1.y()) <= poly.lo.y() + eps || std::min(s0.y(), s1.y()) >= poly.hi.y() - eps)
                return false;
            const std::size_t n = poly.vertices.size();
            auto separatedAlong = [&](const Eigen::Vector2d &axis) {
                const double norm = axis.norm();
                if (norm == 0.0)
                    return false;
                double pMin = kInfinity, pMax = -kInfinity;
                for (const auto &v : poly.vertices)
                {
                    const double d = axis.dot(v) / norm;
                    pMin = std::min(pMin, d);
                    pMax = std::max(pMax, d);
                }
                const double a = axis.dot(s0) / norm, b = axis.dot(s1) / norm;
                return std::max(a, b) <= pMin + eps || std::min(a, b) >= pMax - eps;
            };
            for (std::size_t i = 0; i < n; ++i)
            {
                const Eigen::Vector2d edge = poly.vertices[(i + 1) % n] - poly.vertices[i];
                if (separatedAlong(Eigen::Vector2d(edge.y(), -edge.x())))
                    return false;
            }
            const Eigen::Vector2d d = s1 - s0;
            return !separatedAlong(Eigen::Vector2d(d.y(), -d.x()));
        }
    }  // namespace

    ReferencePath shortestReferencePath2D(const World &world, const Eigen::Vector3d &start3,
                                          const Eigen::Vector3d &goal3, double radius, ReferenceInflation inflation)
    {
        if (world.dimension() != 2)
            throw std::invalid_argument("shortestReferencePath2D needs a 2D world");
        if (!(radius > 0.0) || !std::isfinite(radius))
            throw std::invalid_argument("shortestReferencePath2D: radius must be positive");

        const double eighth = M_PI / 8.0;
        const double apothem = inflation == ReferenceInflation::CircumscribedOctagon ? radius : radius * std::cos(eighth);
        const double halfEdge =
            inflation == ReferenceInflation::CircumscribedOctagon ? radius * std::tan(eighth) : radius * std::sin(eighth);

        const Bounds &bounds = world.bounds();
        const double scale = 1.0 + bounds.size().head<2>().maxCoeff();
        const double eps = 1e-9 * scale;

        std::vector<ConvexPolygon> polygons;
        for (const Box &b : world.obstacles())
            polygons.push_back(grownBox(b, apothem, halfEdge));
        const std::size_t obstacleCount = polygons.size();
        // The outside of the bounds, as four slabs (their corners are never on a shortest path).
        const double x0 = bounds.min.x(), y0 = bounds.min.y(), x1 = bounds.max.x(), y1 = bounds.max.y();
        const double far = 10.0 * scale;
        polygons.push_back(rectangle(x0 - far, y0 - far, x0, y1 + far));
        polygons.push_back(rectangle(x1, y0 - far, x1 + far, y1 + far));
        polygons.push_back(rectangle(x0, y0 - far, x1, y0));
        polygons.push_back(rectangle(x0, y1, x1, y1 + far));

        auto blocked = [&](const Eigen::Vector2d &p) {
            for (const auto &poly : polygons)
                if (strictlyInside(poly, p, eps))
                    return true;
            return false;
        };
        auto visible = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
            for (const auto &poly : polygons)
                if (crossesInterior(poly, a, b, eps))
                    return false;
            return true;
        };

        const Eigen::Vector2d start = start3.head<2>(), goal = goal3.head<2>();
        ReferencePath result;
        if (blocked(start) || blocked(goal))
            return result;

        // Nodes: start, goal, then every octagon vertex that is not inside another obstacle or outside
        // the bounds.
        std::vector<Eigen::Vector2d> nodes{start, goal};
        for (std::size_t i = 0; i < obstacleCount; ++i)
            for (const auto &v : polygons[i].vertices)
                if (!blocked(v))
                    nodes.push_back(v);

        // A* (Euclidean heuristic, consistent) with edges checked only when they would improve a node.
        const std::size_t n = nodes.size();
        std::vector<double> cost(n, kInfinity);
        std::vector<std::size_t> parent(n, n);
        std::vector<char> closed(n, 0);
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        cost[0] = 0.0;
        open.push({(goal - start).norm(), 0});
        while (!open.empty())
        {
            const std::size_t u = open.top().second;
            open.pop();
            if (closed[u])
                continue;
            closed[u] = 1;
            if (u == 1)
                break;
            for (std::size_t v = 0; v < n; ++v)
            {
                if (closed[v] || v == u)
                    continue;
                const double candidate = cost[u] + (nodes[v] - nodes[u]).norm();
                if (candidate >= cost[v] || !visible(nodes[u], nodes[v]))
                    continue;
                cost[v] = candidate;
                parent[v] = u;
                open.push({candidate + (goal - nodes[v]).norm(), v});
            }
        }
        if (!(cost[1] < kInfinity))
            return result;
        result.length = cost[1];
        for (std::size_t v = 1; v != n; v = parent[v])
        {
            result.points.push_back(nodes[v]);
            if (v == 0)
                break;
        }
        std::reverse(result.points.begin(), result.points.end());
        return result;
    }

    double shortestPathLength2D(const World &world, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                                double radius)
    {
        return shortestReferencePath2D(world, start, goal, radius, ReferenceInflation::CircumscribedOctagon).length;
    }

    double shortestPathLowerBound2D(const World &world, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                                    double radius)
    {
        return shortestReferencePath2D(world, start, goal, radius, ReferenceInflation::InscribedOctagon).length;
    }
}  // namespace bgonav
